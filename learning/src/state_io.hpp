#pragma once
// Binary state for checkpoints: little-endian PODs, float arrays and network parameters, in the
// order written. The reader throws Error(kInvalidData) when the bytes run out or do not fit.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "tsd/core/error.hpp"
#include "tsd/learning/mlp.hpp"

namespace tsd::learning::detail {

class StateWriter {
 public:
  template <typename T>
  void pod(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void floats(const float* p, std::size_t n) {
    pod(static_cast<std::uint64_t>(n));
    out_.append(reinterpret_cast<const char*>(p), n * sizeof(float));
  }
  template <typename T>
  void vec(const std::vector<T>& v, std::size_t n) {
    pod(static_cast<std::uint64_t>(n));
    out_.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void params(const MlpParams& p) {
    pod(static_cast<std::uint64_t>(p.weights.size()));
    for (std::size_t l = 0; l < p.weights.size(); ++l) {
      pod(static_cast<std::int64_t>(p.weights[l].rows()));
      pod(static_cast<std::int64_t>(p.weights[l].cols()));
      floats(p.weights[l].data(), static_cast<std::size_t>(p.weights[l].size()));
      floats(p.biases[l].data(), static_cast<std::size_t>(p.biases[l].size()));
    }
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class StateReader {
 public:
  explicit StateReader(const std::string& in) : in_(in) {}
  template <typename T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  /// Reads a float array of exactly `n` values into `p`.
  void floats(float* p, std::size_t n) {
    if (pod<std::uint64_t>() != n) fail("an array of the wrong size");
    need(n * sizeof(float));
    std::memcpy(p, in_.data() + pos_, n * sizeof(float));
    pos_ += n * sizeof(float);
  }
  /// Reads an array of at most `max` values into v (resized to what was written).
  template <typename T>
  void vec(std::vector<T>& v, std::size_t max) {
    const auto n = pod<std::uint64_t>();
    if (n > max) fail("an array larger than its buffer");
    need(n * sizeof(T));
    std::memcpy(v.data(), in_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  /// Reads parameters into `p`, which must have the written layout.
  void params(MlpParams& p) {
    if (pod<std::uint64_t>() != p.weights.size()) fail("a network of another depth");
    for (std::size_t l = 0; l < p.weights.size(); ++l) {
      const auto r = pod<std::int64_t>();
      const auto c = pod<std::int64_t>();
      if (r != p.weights[l].rows() || c != p.weights[l].cols()) fail("a network of another shape");
      floats(p.weights[l].data(), static_cast<std::size_t>(p.weights[l].size()));
      floats(p.biases[l].data(), static_cast<std::size_t>(p.biases[l].size()));
    }
  }
  bool done() const { return pos_ == in_.size(); }
  [[noreturn]] static void fail(const std::string& what) {
    throw Error(ErrorKind::kInvalidData, "", "not a checkpoint of this run: " + what);
  }

 private:
  void need(std::size_t n) const {
    if (in_.size() - pos_ < n) fail("truncated");
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace tsd::learning::detail
