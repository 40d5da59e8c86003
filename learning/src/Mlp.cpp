#include "ompl_dqn/learning/Mlp.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "Kernels.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::learning {

namespace detail {
const int OMPL_DQN_EIGEN_ABI_NAME(EIGEN_MAX_ALIGN_BYTES) = EIGEN_MAX_ALIGN_BYTES;
}  // namespace detail

namespace {

template <typename S>
using MatrixOf = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

// c = op(a) op(b) (op: the transpose where asked; c aliases neither): the float network's products on the
// kernels this CPU runs best (Kernels.h), the double one's (gradient checks) on Eigen here.
template <typename S>
void multiply(const Eigen::Ref<const MatrixOf<S>>& a, bool transA, const Eigen::Ref<const MatrixOf<S>>& b,
              bool transB, MatrixOf<S>& c) {
  const Eigen::Index m = transA ? a.cols() : a.rows(), k = transA ? a.rows() : a.cols();
  const Eigen::Index n = transB ? b.rows() : b.cols();
  c.resize(m, n);
  if constexpr (std::is_same_v<S, float>) {
    if (n == 1 && !transA && !transB)  // one observation: its zero inputs skipped, the same sums
      kernels::active().gemvSparse(m, k, a.data(), a.outerStride(), b.data(), c.data());
    else
      kernels::active().gemm(transA, transB, m, n, k, a.data(), a.outerStride(), b.data(), b.outerStride(),
                             c.data());
  } else if (!transA && !transB) {
    c.noalias() = a * b;
  } else if (!transA) {
    c.noalias() = a * b.transpose();
  } else if (!transB) {
    c.noalias() = a.transpose() * b;
  } else {
    c.noalias() = a.transpose() * b.transpose();
  }
}

}  // namespace

template <typename S>
MlpT<S>::MlpT(const std::vector<int>& sizes, std::mt19937_64& rng) {
  if (sizes.size() < 2) throw std::invalid_argument("network needs at least an input and an output size");
  for (int s : sizes)
    if (s < 1) throw std::invalid_argument("network layer sizes must be positive");
  for (std::size_t k = 0; k + 1 < sizes.size(); ++k) {
    DenseLayer l;
    l.w.resize(sizes[k + 1], sizes[k]);
    l.b = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(sizes[k + 1]);
    const double limit = std::sqrt(6.0 / sizes[k]);  // He uniform, suited to ReLU
    // Engine output mapped to [-limit, limit) by hand, identical on every standard library.
    for (Eigen::Index i = 0; i < l.w.size(); ++i) {
      const double u = maps::uniform01(rng);
      l.w.data()[i] = static_cast<S>(static_cast<float>((2.0 * u - 1.0) * limit));
    }
    layers_.push_back(std::move(l));
  }
}

template <typename S>
MlpT<S>::MlpT(std::vector<DenseLayer> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("network without layers");
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    if (layers_[k].w.rows() != layers_[k].b.size()) throw std::invalid_argument("layer bias size mismatch");
    if (k > 0 && layers_[k].w.cols() != layers_[k - 1].w.rows())
      throw std::invalid_argument("layer size mismatch");
  }
}

template <typename S>
std::vector<int> MlpT<S>::sizes() const {
  std::vector<int> s{inputSize()};
  for (const auto& l : layers_) s.push_back(static_cast<int>(l.w.rows()));
  return s;
}

template <typename S>
void MlpT<S>::aggregate(const Matrix& last, Matrix& out) const {
  if (!dueling_) {
    out = last;
    return;
  }
  const Eigen::Index n = last.rows() - 1;
  out = last.bottomRows(n);
  const Eigen::Matrix<S, 1, Eigen::Dynamic> shift = last.row(0) - out.colwise().mean();
  out.rowwise() += shift;
}

template <typename S>
void MlpT<S>::propagate(const Eigen::Ref<const Matrix>& x, Matrix* layerOutputs, Matrix& out) const {
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    Matrix& y = layerOutputs[k];
    if (k == 0)
      multiply<S>(layers_[0].w, false, x, false, y);
    else
      multiply<S>(layers_[k].w, false, layerOutputs[k - 1], false, y);
    y.colwise() += layers_[k].b;
    if (k + 1 < layers_.size()) y = y.cwiseMax(S(0));
  }
  if (dueling_)
    aggregate(layerOutputs[layers_.size() - 1], out);
  else
    out = layerOutputs[layers_.size() - 1];
  if (inputSkip_ >= 0) out += x.middleRows(inputSkip_, outputSize());
}

template <typename S>
const typename MlpT<S>::Matrix& MlpT<S>::forward(const Matrix& x) {
  activations_.resize(layers_.size() + 1);
  activations_[0] = x;
  propagate(activations_[0], activations_.data() + 1, output_);
  return output_;
}

template <typename S>
typename MlpT<S>::Matrix MlpT<S>::predict(const Matrix& x) const {
  std::vector<Matrix> layerOutputs(layers_.size());
  Matrix out;
  propagate(x, layerOutputs.data(), out);
  return out;
}

template <typename S>
void MlpT<S>::predictSample(const S* x, S* out, std::vector<Matrix>& layerOutputs, Matrix& last) const {
  layerOutputs.resize(layers_.size());
  propagate(Eigen::Map<const Matrix>(x, inputSize(), 1), layerOutputs.data(), last);
  for (int a = 0; a < outputSize(); ++a) out[a] = last(a, 0);
}

template <typename S>
void MlpT<S>::setInputSkip(int offset) {
  if (offset != -1 && (offset < 0 || layers_.empty() || offset + outputSize() > inputSize()))
    throw std::invalid_argument("the residual input does not fit the network's input");
  inputSkip_ = offset;
}

template <typename S>
void MlpT<S>::setDueling(bool on) {
  if (on && (layers_.empty() || layers_.back().w.rows() < 2))
    throw std::invalid_argument("a dueling head needs a value and at least one advantage in the last layer");
  const bool before = dueling_;
  dueling_ = on;
  if (inputSkip_ >= 0 && inputSkip_ + outputSize() > inputSize()) {
    dueling_ = before;
    throw std::invalid_argument("the residual input does not fit the network's input");
  }
}

template <typename S>
void MlpT<S>::backward(const Matrix& gradOutput, Gradients& grads) {
  if (activations_.size() != layers_.size() + 1) throw std::logic_error("Mlp::backward before forward");
  if (grads.size() != layers_.size()) grads = zeroGradients();
  if (dueling_) {
    // The aggregation's transpose: dL/dV = sum_a dL/dQ_a, dL/dA_a = dL/dQ_a - mean_b dL/dQ_b.
    delta_.resize(gradOutput.rows() + 1, gradOutput.cols());
    delta_.row(0) = gradOutput.colwise().sum();
    delta_.bottomRows(gradOutput.rows()) = gradOutput.rowwise() - gradOutput.colwise().mean();
  } else {
    delta_ = gradOutput;
  }
  for (std::size_t k = layers_.size(); k-- > 0;) {
    multiply<S>(delta_, false, activations_[k], true, grads[k].w);
    grads[k].b = delta_.rowwise().sum();
    if (k == 0) break;
    multiply<S>(layers_[k].w, true, delta_, false, next_);
    // ReLU derivative: pass where the hidden activation was positive.
    if constexpr (std::is_same_v<S, float>) {
      delta_.resize(next_.rows(), next_.cols());
      kernels::active().reluGrad(next_.size(), activations_[k].data(), next_.data(), delta_.data());
    } else {
      delta_ = (activations_[k].array() > S(0)).select(next_, S(0));
    }
  }
}

template <typename S>
typename MlpT<S>::Gradients MlpT<S>::zeroGradients() const {
  Gradients g;
  for (const auto& l : layers_)
    g.push_back(
        {Matrix::Zero(l.w.rows(), l.w.cols()), Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(l.b.size())});
  return g;
}

template <typename S>
std::size_t MlpT<S>::parameterCount() const {
  std::size_t n = 0;
  for (const auto& l : layers_) n += static_cast<std::size_t>(l.w.size() + l.b.size());
  return n;
}

template class MlpT<float>;
template class MlpT<double>;

void AdamConfig::validate() const {
  if (!(learningRate > 0.0) || !std::isfinite(learningRate))
    throw std::invalid_argument("learning rate must be positive");
  if (!(beta1 >= 0.0 && beta1 < 1.0)) throw std::invalid_argument("adam beta1 must be in [0, 1)");
  if (!(beta2 >= 0.0 && beta2 < 1.0)) throw std::invalid_argument("adam beta2 must be in [0, 1)");
  if (!(epsilon > 0.0)) throw std::invalid_argument("adam epsilon must be positive");
}

Adam::Adam(const Mlp& net, const AdamConfig& config) : config_(config) {
  config.validate();
  m_ = net.zeroGradients();
  v_ = net.zeroGradients();
}

void Adam::step(Mlp& net, const Gradients& grads) {
  ++t_;
  const float b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  const double c1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const float lr = static_cast<float>(config_.learningRate * std::sqrt(c2) / c1);
  const float eps = static_cast<float>(config_.epsilon * std::sqrt(c2));
  auto& layers = net.layers();
  const auto update = [&](auto& p, auto& m, auto& v, const auto& g) {
    kernels::active().adam(p.size(), p.data(), m.data(), v.data(), g.data(), b1, b2, lr, eps);
  };
  for (std::size_t k = 0; k < layers.size(); ++k) {
    update(layers[k].w, m_[k].w, v_[k].w, grads[k].w);
    update(layers[k].b, m_[k].b, v_[k].b, grads[k].b);
  }
}

double clipGradientNorm(Gradients& grads, double maxNorm) {
  double sq = 0.0;
  for (const auto& g : grads)
    sq += static_cast<double>(g.w.squaredNorm()) + static_cast<double>(g.b.squaredNorm());
  const double norm = std::sqrt(sq);
  if (maxNorm > 0.0 && norm > maxNorm) {
    const float s = static_cast<float>(maxNorm / norm);
    for (auto& g : grads) {
      g.w *= s;
      g.b *= s;
    }
  }
  return norm;
}

}  // namespace ompl_dqn::learning
