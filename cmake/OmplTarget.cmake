# Debian's OMPL 1.5 CMake config defines variables only. Wrap them in an
# imported target so that our targets can link ompl::ompl and export that link.
# OMPL's config also needs Boost.Filesystem and Boost.System (libboost-filesystem-dev,
# libboost-system-dev), which libompl-dev does not pull in.
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem system serialization)
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::filesystem;Boost::system;Boost::serialization")
endif()
