#pragma once
// Planner parameters that follow OMPL's ParamSet convention for bad values: setParam() returns false and
// logs an OMPL_ERROR naming the parameter and the fault, the value is left as it was, and nothing is thrown.
// The planners' C++ setters keep throwing ompl::Exception for direct callers.

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace ompl_dqn::plugin {

/// \brief A SpecificParam whose setValue() turns the setter's ompl::Exception (and a value of the wrong
/// form) into false with an OMPL_ERROR line.
template <typename T>
class CheckedParam : public ompl::base::SpecificParam<T> {
 public:
  using ompl::base::SpecificParam<T>::SpecificParam;

  bool setValue(const std::string& value) override {
    T converted;
    try {
      converted = this->lexical_cast(value);
    } catch (const std::exception&) {  // std::invalid_argument, or OMPL's std::runtime_error for a real
      OMPL_ERROR("parameter '%s': '%s' is not a value of its type", this->name_.c_str(), value.c_str());
      return false;
    }
    try {
      this->setter_(converted);
      return true;
    } catch (const ompl::Exception& e) {
      OMPL_ERROR("parameter '%s' refuses '%s': %s", this->name_.c_str(), value.c_str(), e.what());
    }
    return false;
  }
};

/// \brief Declares the parameter \p name of \p planner (setter and getter are its member functions) with the
/// range suggestion \p range, following OMPL's convention above.
template <typename T, typename P, typename Setter, typename Getter>
void declareCheckedParam(ompl::base::ParamSet& params, const std::string& name, P* planner, Setter setter,
                         Getter getter, const std::string& range = "") {
  auto p = std::make_shared<CheckedParam<T>>(
      name, [planner, setter](T v) { (planner->*setter)(v); },
      [planner, getter]() { return (planner->*getter)(); });
  if (!range.empty()) p->setRangeSuggestion(range);
  params.add(p);
}

}  // namespace ompl_dqn::plugin
