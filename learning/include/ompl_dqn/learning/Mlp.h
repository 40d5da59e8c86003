#pragma once
/// \file Mlp.h
/// \brief A multilayer perceptron on Eigen (float): ReLU hidden layers, a linear output layer (optionally a
/// dueling head), batch-wise.

#include <Eigen/Core>
#include <random>
#include <vector>

namespace ompl_dqn::learning {

namespace detail {
// Eigen's alignment must agree between the library and every translation unit that shares its matrices. The
// library defines eigenMaxAlignBytes<N> for the alignment it was built with; each unit that includes this
// header refers to the one of its own alignment, so a unit built with other architecture flags fails to link
// ("undefined reference to ...eigenMaxAlignBytes16": build it with the library's flags, e.g. -march=native)
// instead of corrupting memory at run time.
#define OMPL_DQN_EIGEN_ABI_NAME2(n) eigenMaxAlignBytes##n
#define OMPL_DQN_EIGEN_ABI_NAME(n) OMPL_DQN_EIGEN_ABI_NAME2(n)
extern const int OMPL_DQN_EIGEN_ABI_NAME(EIGEN_MAX_ALIGN_BYTES);
[[gnu::used]] static const int* const kEigenAbiCheck = &OMPL_DQN_EIGEN_ABI_NAME(EIGEN_MAX_ALIGN_BYTES);
}  // namespace detail

/// \brief One dense layer y = W x + b.
template <typename S>
struct DenseLayerT {
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> w;  ///< out x in.
  Eigen::Matrix<S, Eigen::Dynamic, 1> b;               ///< out.
};

/// \brief MLP with sizes {in, h1, ..., out}: ReLU after every layer but the last. Instantiated for float (the
/// learner) and double (gradient checks).
///
/// With the dueling head (setDueling(); Wang et al., 2016, "Dueling network architectures for deep
/// reinforcement learning", equation (9)) the last layer's rows are a state value V (row 0) and one advantage
/// A_a per output (rows 1..n), and a fixed aggregation maps them to the outputs Q_a = V + A_a - mean_b A_b.
/// The two streams share the whole trunk (each is one linear map of the last hidden layer, with no hidden
/// layer of its own): the aggregating form of Wang et al.'s head on a shared trunk. forward() and predict()
/// apply the aggregation, backward() its transpose; the residual input skip is added after it.
template <typename S>
class MlpT {
 public:
  /// \brief Column-major matrix; a batch is one column per sample.
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  /// \brief One layer.
  using DenseLayer = DenseLayerT<S>;
  /// \brief Gradients of every layer, shaped like the layers.
  using Gradients = std::vector<DenseLayer>;

  /// \brief An empty network.
  MlpT() = default;
  /// \brief He-uniform initialised weights, zero biases, from \p rng. Throws std::invalid_argument on fewer
  /// than two sizes or a size < 1.
  MlpT(const std::vector<int>& sizes, std::mt19937_64& rng);
  /// \brief A network with the given layers (shapes are checked).
  explicit MlpT(std::vector<DenseLayer> layers);
  /// \brief The same network in another scalar type.
  template <typename T>
  MlpT<T> cast() const {
    std::vector<DenseLayerT<T>> l;
    for (const auto& x : layers_) l.push_back({x.w.template cast<T>(), x.b.template cast<T>()});
    MlpT<T> out(std::move(l));
    out.setDueling(dueling_);
    out.setInputSkip(inputSkip_);
    return out;
  }

  /// \brief Layer sizes as stored, input first (with the dueling head the last is outputSize() + 1: the value
  /// and the advantages).
  std::vector<int> sizes() const;
  /// \brief Input size.
  int inputSize() const { return static_cast<int>(layers_.front().w.cols()); }
  /// \brief Output size: the number of outputs of forward() and predict() (the actions' values).
  int outputSize() const { return static_cast<int>(layers_.back().w.rows()) - (dueling_ ? 1 : 0); }
  /// \brief Switches the dueling head on or off: the last layer's rows are then read as (V, A_1..A_n) and
  /// aggregated to n outputs (see the class comment). Not a parameter: the weights stay as they are. Throws
  /// std::invalid_argument when the last layer has fewer than 2 rows or the residual input no longer fits.
  void setDueling(bool on);
  /// \brief Whether the last layer is a dueling head.
  bool dueling() const { return dueling_; }
  /// \brief The outputs from the last layer's values \p last (one column per sample), before the residual
  /// input: Q = V + A - mean(A) a column with the dueling head, \p last itself without it.
  void aggregate(const Matrix& last, Matrix& out) const;
  /// \brief A residual input: the outputSize() inputs from index \p offset on are added to the outputs
  /// (outputs = layers(x) + x[offset, offset + out)), a prior the layers learn a correction of; -1: none.
  /// Not a parameter: the gradients are the layers'. Throws std::invalid_argument when the range does not
  /// fit the input.
  void setInputSkip(int offset);
  /// \brief The residual input's first index (-1: none).
  int inputSkip() const { return inputSkip_; }
  /// \brief The layers.
  const std::vector<DenseLayer>& layers() const { return layers_; }
  /// \brief Mutable layers (for the optimiser and for loading).
  std::vector<DenseLayer>& layers() { return layers_; }

  /// \brief Outputs for a batch \p x (in x B); keeps the activations for backward().
  const Matrix& forward(const Matrix& x);
  /// \brief Outputs for a batch without keeping anything for backward (const, thread-compatible).
  Matrix predict(const Matrix& x) const;
  /// \brief The outputs of one sample \p x (inputSize() values) into \p out (outputSize() values), with the
  /// caller's scratch \p layerOutputs and \p last (sized on the first call, reused without allocating
  /// after it): the rollout's hot path.
  void predictSample(const S* x, S* out, std::vector<Matrix>& layerOutputs, Matrix& last) const;
  /// \brief The one forward pass of the code base (forward, predict and predictSample are this): \p x
  /// (inputSize() x B) through every layer into layerOutputs[0..L) (layer k's output, after the ReLU when
  /// hidden), then the head (the dueling aggregation) and the residual input into \p out.
  void propagate(const Eigen::Ref<const Matrix>& x, Matrix* layerOutputs, Matrix& out) const;
  /// \brief Gradients of the loss with respect to every parameter, given dL/d(output) of the last forward().
  void backward(const Matrix& gradOutput, Gradients& grads);
  /// \brief Zero-filled gradients shaped like the layers.
  Gradients zeroGradients() const;
  /// \brief Total number of parameters.
  std::size_t parameterCount() const;

 private:
  std::vector<DenseLayer> layers_;
  int inputSkip_{-1};
  bool dueling_{false};
  std::vector<Matrix>
      activations_;  // activations_[0] = input, [k] = output of layer k-1 (after ReLU if hidden)
  Matrix output_;    // the dueling head's aggregated outputs (without the head: activations_.back())
  Matrix delta_, next_;
};

/// \brief The learner's network.
using Mlp = MlpT<float>;
/// \brief Float column-major matrix; a batch is one column per sample.
using Matrix = Mlp::Matrix;
/// \brief Float column vector.
using Vector = Eigen::VectorXf;
/// \brief A float layer.
using DenseLayer = Mlp::DenseLayer;
/// \brief Float gradients.
using Gradients = Mlp::Gradients;

extern template class MlpT<float>;
extern template class MlpT<double>;

/// \brief Adam (Kingma and Ba, 2015).
struct AdamConfig {
  double learningRate{1e-3};  ///< Step size.
  double beta1{0.9};          ///< First-moment decay.
  double beta2{0.999};        ///< Second-moment decay.
  double epsilon{1e-8};       ///< Denominator guard.
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief Adam's moment estimates for one network.
class Adam {
 public:
  /// \brief Moments shaped like \p net.
  Adam(const Mlp& net, const AdamConfig& config);
  /// \brief One step on \p net with \p grads.
  void step(Mlp& net, const Gradients& grads);
  /// \brief Steps taken.
  long steps() const { return t_; }
  /// \brief First moments (for checkpoints).
  Gradients& firstMoments() { return m_; }
  const Gradients& firstMoments() const { return m_; }
  /// \brief Second moments (for checkpoints).
  Gradients& secondMoments() { return v_; }
  const Gradients& secondMoments() const { return v_; }
  /// \brief Sets the step count (for checkpoints).
  void setSteps(long t) { t_ = t; }
  /// \brief The configuration.
  const AdamConfig& config() const { return config_; }
  /// \brief Changes the step size (learning-rate schedules).
  void setLearningRate(double lr) { config_.learningRate = lr; }

 private:
  AdamConfig config_;
  Gradients m_, v_;
  long t_{0};
};

/// \brief Scales \p grads so that their global L2 norm is at most \p maxNorm; returns the norm before.
double clipGradientNorm(Gradients& grads, double maxNorm);

}  // namespace ompl_dqn::learning
