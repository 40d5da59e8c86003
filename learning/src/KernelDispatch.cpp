// Which table of the learner's hot kernels runs (Kernels.h): chosen once, at the first call.
#include "Kernels.h"

#ifdef OMPL_DQN_AVX2_KERNELS
extern "C" const ompl_dqn::learning::kernels::Table* ompl_dqn_kernels_avx2();
#endif

namespace ompl_dqn::learning::kernels {
namespace {

const Table& choose() {
#ifdef OMPL_DQN_AVX2_KERNELS
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return *ompl_dqn_kernels_avx2();
#endif
  return builtIn();
}

}  // namespace

const Table& active() {
  static const Table& table = choose();
  return table;
}

}  // namespace ompl_dqn::learning::kernels
