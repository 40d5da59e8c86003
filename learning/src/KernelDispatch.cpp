// Which table of the learner's hot kernels runs (Kernels.h): chosen once, at the first call.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

#include "Kernels.h"

#ifdef OMPL_DQN_AVX2_KERNELS
extern "C" const ompl_dqn::learning::kernels::Table* ompl_dqn_kernels_avx2();
#endif
#ifdef OMPL_DQN_AVX512_KERNELS
extern "C" const ompl_dqn::learning::kernels::Table* ompl_dqn_kernels_avx512();
#endif

namespace ompl_dqn::learning::kernels {

std::vector<const Table*> available() {
  std::vector<const Table*> tables;
#if defined(OMPL_DQN_AVX2_KERNELS) || defined(OMPL_DQN_AVX512_KERNELS)
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
#ifdef OMPL_DQN_AVX512_KERNELS
  if (avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    tables.push_back(ompl_dqn_kernels_avx512());
#endif
#ifdef OMPL_DQN_AVX2_KERNELS
  if (avx2) tables.push_back(ompl_dqn_kernels_avx2());
#endif
  tables.push_back(&builtIn());
  return tables;
}

namespace {

const Table& choose() {
  const std::vector<const Table*> tables = available();
  const char* wanted = std::getenv("OMPL_DQN_KERNELS");
  if (wanted == nullptr || *wanted == '\0') return *tables.front();
  for (const Table* t : tables)
    if (std::strcmp(t->name, wanted) == 0) return *t;
  std::cerr << "ompl_dqn: OMPL_DQN_KERNELS=" << wanted << " is not a kernel table this build and CPU run (";
  for (std::size_t i = 0; i < tables.size(); ++i) std::cerr << (i ? ", " : "") << tables[i]->name;
  std::cerr << "); using " << tables.front()->name << "\n";
  return *tables.front();
}

}  // namespace

const Table& active() {
  static const Table& table = choose();
  return table;
}

}  // namespace ompl_dqn::learning::kernels
