#pragma once
/// \file QuantizedNetwork.h
/// \brief An inference-only copy of an Mlp for one observation at a time, with int8 weights: the planner's
/// forward pass (Policy's default precision). No Eigen type here (see Policy.h).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_dqn::learning {

template <typename S>
class MlpT;

/// \brief The network of an Mlp (MlpT<float>) quantized for inference: every hidden layer holds int8 weights
/// with one float scale per row (symmetric: scale = max |w| / 127 of the row) and fp32 biases, and reads
/// its input quantized per vector (dynamic symmetric scale max |x| / 127; int32 accumulation, exact); its
/// output is dequantized to fp32, biased and passed through the ReLU. The last layer stays fp32 (a few
/// hundred weights; it reads the fp32 activations), followed by the same dueling aggregation and residual
/// input as Mlp::propagate. Where the Mlp has a residual input (Mlp::setInputSkip), the first layer's input
/// is quantized in three segments with a scale each (before, the residual values, after), so that the
/// residual prior's range (up to kPriorFloor cells) does not coarsen the window's 0/1 cells.
///
/// The int8 product runs on a portable C++ kernel or, where the CPU has it (checked at run time), an AVX2
/// kernel; both compute the same int32 sums, so the outputs do not depend on the kernel. Holds its own
/// scratch: one object per thread.
class QuantizedNetwork {
 public:
  /// \brief The int8 matrix-vector kernels.
  enum class Kernel {
    Portable,  ///< Plain C++ (any x86-64, any compiler flags).
    Avx2       ///< AVX2 (vpmaddubsw), chosen at run time with __builtin_cpu_supports.
  };

  /// \brief An empty network (predictSample is not callable).
  QuantizedNetwork() = default;
  /// \brief The quantized copy of \p network, on the best kernel this CPU runs.
  explicit QuantizedNetwork(const MlpT<float>& network);

  /// \brief Input size.
  int inputSize() const { return inputSize_; }
  /// \brief Output size (the actions' values).
  int outputSize() const { return outputSize_; }
  /// \brief The outputs of one sample \p x (inputSize() values) into \p out (outputSize() values); does not
  /// allocate.
  void predictSample(const float* x, float* out) const;

  /// \brief The kernel in use.
  Kernel kernel() const { return kernel_; }
  /// \brief Selects \p kernel; throws std::invalid_argument when this CPU does not run it.
  void setKernel(Kernel kernel);
  /// \brief Whether this CPU runs \p kernel.
  static bool kernelAvailable(Kernel kernel);
  /// \brief The fastest kernel this CPU runs.
  static Kernel bestKernel();
  /// \brief Bytes of weights, scales and biases read by one predictSample.
  std::size_t parameterBytes() const;

 private:
  // A hidden layer: rows x cols int8 weights, padded to rowBlocks blocks of 8 rows and groups of 4 columns,
  // stored block by block, group by group, as 8 rows x 4 columns (row-major): 32 bytes, one AVX2 register.
  struct Int8Layer {
    int rows{0}, cols{0}, rowBlocks{0}, groups{0};
    std::vector<std::int8_t> w;
    std::vector<float> rowScale, bias;  // rowBlocks * 8 each (0 in the padding)
    // The input's segments, each quantized with its own scale: column ranges [from, to) of the layer's input
    // and where each starts in the padded layout (a multiple of 4 columns).
    struct Segment {
      int from, to, paddedFrom;
    };
    std::vector<Segment> segments;
  };

  int inputSize_{0}, outputSize_{0};
  int inputSkip_{-1};
  bool dueling_{false};
  Kernel kernel_{Kernel::Portable};
  std::vector<Int8Layer> hidden_;
  int lastRows_{0}, lastCols_{0};
  std::vector<float> lastW_, lastB_;  // lastW_: chunks of 16 rows (zero-padded), each column by column
  // Scratch: the quantized input of a layer (its padded columns), each segment's int32 sums, the fp32
  // activations of the last layer computed and its input, and the last layer's outputs.
  mutable std::vector<std::int8_t> xq_;
  mutable std::vector<int> groupList_;  // the groups of 4 quantized inputs that are not all 0
  mutable std::vector<float> xScale_;
  mutable std::vector<std::int32_t> acc_;
  mutable std::vector<float> h_, last_;
};

}  // namespace ompl_dqn::learning
