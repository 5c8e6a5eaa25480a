#include "tsd/modelio/model_dir.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/json_int.hpp"
#include "tsd/core/sha256.hpp"

namespace tsd::modelio {
namespace {

static_assert(std::endian::native == std::endian::little, "safetensors are little-endian");

using nlohmann::json;

/// Widest layer and most hidden layers a model.json may declare (the shipped ones: 256 and 3).
constexpr int kMaxWidth = 1 << 16;
constexpr std::size_t kMaxLayers = 64;
/// model.json's record of the SHA-256 of weights.safetensors (as sha256sum prints it).
constexpr const char* kWeightsChecksumKey = "weights_sha256";

[[noreturn]] void corrupt(const std::string& file, const std::string& why) {
  throw Error(ErrorKind::kInvalidData, file, "invalid model: " + why);
}

std::string weight_name(std::size_t l) {
  return "layers." + std::to_string(l) + ".weight";
}
std::string bias_name(std::size_t l) {
  return "layers." + std::to_string(l) + ".bias";
}

}  // namespace

std::string to_safetensors(const learning::Mlp& net) {
  const auto& p = net.params();
  json header = json::object();
  std::string data;
  auto put = [&](const std::string& name, std::vector<long> shape, const auto& values) {
    const std::size_t begin = data.size();
    for (float v : values) data.append(reinterpret_cast<const char*>(&v), sizeof v);
    header[name] = {{"dtype", "F32"}, {"shape", shape}, {"data_offsets", {begin, data.size()}}};
  };
  for (std::size_t l = 0; l < p.weights.size(); ++l) {
    const auto& w = p.weights[l];
    std::vector<float> row_major;
    row_major.reserve(static_cast<std::size_t>(w.size()));
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      for (Eigen::Index j = 0; j < w.cols(); ++j) row_major.push_back(w(i, j));
    }
    put(weight_name(l), {static_cast<long>(w.rows()), static_cast<long>(w.cols())}, row_major);
    put(bias_name(l), {static_cast<long>(p.biases[l].size())},
        std::vector<float>(p.biases[l].data(), p.biases[l].data() + p.biases[l].size()));
  }
  header["__metadata__"] = {{"format", "pt"}};
  std::string h = header.dump();
  while ((8 + h.size()) % 8 != 0) h += ' ';  // align the data, as the reference writer does
  const auto n = static_cast<std::uint64_t>(h.size());
  std::string out(reinterpret_cast<const char*>(&n), 8);
  return out + h + data;
}

void save_model(const std::string& dir, const learning::Mlp& net, const ModelInfo& info) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw Error(ErrorKind::kCantCreate, dir, "cannot create the model directory: " + ec.message());
  }
  json j;
  j["format"] = "tsd-model";
  j["format_version"] = 1;
  j["layout"] = {{"inputs", info.shape.inputs},
                 {"hidden", info.shape.hidden},
                 {"outputs", info.shape.outputs},
                 {"activation", "relu"},
                 {"tensors", "layers.<l>.weight [out, in], layers.<l>.bias [out]; y = W x + b"}};
  j["observation"] =
      !info.observation.empty()
          ? info.observation
          : "eq. (3): 3 stacked frames of eq. (2) [d(r,o), d(r,g), cos/sin bearing(r,o), cos/sin "
            "bearing(r,g)], distances m, bearings in the robot frame";
  j["actions"] = {"B", "F", "LT", "RT", "FL", "FR", "BL", "BR"};
  j["sle_m"] = info.sle_m;
  j["command"] = info.command;
  j["seed"] = info.seed;
  j["commit"] = info.commit;
  j["act_epsilon"] = info.act_epsilon;
  const json extra = json::parse(info.extra_json);
  for (const auto& [k, v] : extra.items()) j[k] = v;
  const std::string weights = to_safetensors(net);
  j[kWeightsChecksumKey] = sha256_hex(weights);
  write_files_atomic({{(std::filesystem::path(dir) / "weights.safetensors").string(), weights},
                      {(std::filesystem::path(dir) / "model.json").string(), j.dump(2) + "\n"}});
}

LoadedModel load_model(const std::string& dir) {
  const std::string meta_path = (std::filesystem::path(dir) / "model.json").string();
  const std::string weights_path = (std::filesystem::path(dir) / "weights.safetensors").string();
  if (!std::filesystem::is_directory(dir)) {
    throw Error(ErrorKind::kNoInput, dir, "no such model directory");
  }
  const std::string meta_text = read_file(meta_path, std::uint64_t{64} << 20);
  json meta;
  try {
    meta = json::parse(meta_text);
  } catch (const json::exception& e) {
    corrupt(meta_path, std::string("not JSON: ") + e.what());
  }
  ModelInfo info;
  std::string checksum;  // model.json's record of the weights' SHA-256 (none in older models)
  try {
    if (meta.at("format") != "tsd-model") corrupt(meta_path, "format is not tsd-model");
    const auto& layout = meta.at("layout");
    info.shape.inputs = json_int(layout.at("inputs"), "layout.inputs", 1, kMaxWidth, meta_path);
    info.shape.hidden.clear();
    for (const json& h : layout.at("hidden")) {
      info.shape.hidden.push_back(json_int(h, "layout.hidden", 1, kMaxWidth, meta_path));
    }
    if (info.shape.hidden.size() > kMaxLayers) {
      corrupt(meta_path, fmt::format("layout.hidden has {} layers, more than {}",
                                     info.shape.hidden.size(), kMaxLayers));
    }
    info.shape.outputs = json_int(layout.at("outputs"), "layout.outputs", 1, kMaxWidth, meta_path);
    info.sle_m = meta.at("sle_m").get<double>();
    info.command = meta.value("command", "");
    if (meta.contains("seed")) {
      info.seed = json_int<std::uint64_t>(meta.at("seed"), "seed", 0,
                                          std::numeric_limits<std::uint64_t>::max(), meta_path);
    }
    if (meta.contains(kWeightsChecksumKey)) {
      checksum = meta.at(kWeightsChecksumKey).get<std::string>();
      if (checksum.size() != 64 ||
          checksum.find_first_not_of("0123456789abcdef") != std::string::npos) {
        corrupt(meta_path, std::string(kWeightsChecksumKey) + " must be 64 lowercase hex digits");
      }
    }
    info.commit = meta.value("commit", "");
    info.observation = meta.value("observation", "");
    info.act_epsilon = meta.value("act_epsilon", 0.0);
    if (!(info.act_epsilon >= 0.0 && info.act_epsilon <= 1.0)) {
      corrupt(meta_path, "act_epsilon must be in [0, 1]");
    }
    json extra = meta;
    for (const char* k : {"format", "format_version", "layout", "observation", "actions", "sle_m",
                          "command", "seed", "commit", "act_epsilon", kWeightsChecksumKey}) {
      extra.erase(k);
    }
    info.extra_json = extra.dump();
  } catch (const json::exception& e) {
    corrupt(meta_path, std::string("missing or mistyped field: ") + e.what());
  }
  try {
    info.shape.validate();
  } catch (const Error& e) {
    corrupt(meta_path, std::string("layout: ") + e.subject() + " " + e.what());
  }

  const std::string bytes = read_file(weights_path);
  if (!checksum.empty() && sha256_hex(bytes) != checksum) {
    corrupt(weights_path,
            fmt::format("its SHA-256 is {}, model.json records {} (a damaged file, or the "
                        "weights of another model)",
                        sha256_hex(bytes), checksum));
  }
  if (bytes.size() < 8) corrupt(weights_path, "truncated: shorter than the 8-byte header length");
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  if (n > bytes.size() - 8) {
    corrupt(weights_path, "truncated: the header runs past the end of the file");
  }
  json header;
  try {
    header = json::parse(bytes.substr(8, n));
  } catch (const json::exception&) {
    corrupt(weights_path, "the header is not JSON");
  }
  const std::size_t data_begin = 8 + n;
  const std::size_t data_size = bytes.size() - data_begin;
  // The layout's weights must fit in the file before any of them is allocated.
  std::uint64_t floats = 0;
  int width = info.shape.inputs;
  for (std::size_t l = 0; l <= info.shape.hidden.size(); ++l) {
    const int next = l < info.shape.hidden.size() ? info.shape.hidden[l] : info.shape.outputs;
    floats += static_cast<std::uint64_t>(width + 1) * static_cast<std::uint64_t>(next);
    width = next;
  }
  if (floats * sizeof(float) > data_size) {
    corrupt(weights_path, fmt::format("truncated: the layout needs {} bytes of weights, the file "
                                      "holds {}",
                                      floats * sizeof(float), data_size));
  }
  learning::Mlp net(info.shape, 0);
  auto read = [&](const std::string& name, long rows, long cols, float* dst, bool transpose) {
    if (!header.contains(name)) corrupt(weights_path, "tensor " + name + " is missing");
    const json& t = header[name];
    std::vector<long> want = cols > 0 ? std::vector<long>{rows, cols} : std::vector<long>{rows};
    try {
      if (t.at("dtype") != "F32") corrupt(weights_path, "tensor " + name + " is not F32");
      std::vector<long> shape;
      for (const json& d : t.at("shape")) {
        shape.push_back(json_int<long>(d, "tensor " + name + " shape", 0, kMaxWidth, weights_path));
      }
      if (shape != want) {
        corrupt(weights_path, "tensor " + name + " has shape " + t.at("shape").dump() +
                                  ", the layout says " + json(want).dump());
      }
      std::vector<std::size_t> off;
      for (const json& o : t.at("data_offsets")) {
        off.push_back(json_int<std::size_t>(o, "tensor " + name + " data offset", 0,
                                            std::numeric_limits<std::size_t>::max(), weights_path));
      }
      const std::size_t count = static_cast<std::size_t>(rows * std::max(cols, 1L));
      if (off.size() != 2 || off[1] < off[0] || off[1] - off[0] != count * sizeof(float) ||
          off[1] > data_size) {
        corrupt(weights_path, "tensor " + name + " has data offsets outside the file (truncated?)");
      }
      const char* src = bytes.data() + data_begin + off[0];
      for (std::size_t k = 0; k < count; ++k) {
        float v = 0;
        std::memcpy(&v, src + k * sizeof(float), sizeof v);
        if (!std::isfinite(v)) {
          corrupt(weights_path, "tensor " + name + " holds a non-finite value");
        }
        // Row-major in the file; Eigen matrices are column-major.
        const std::size_t at =
            transpose ? (k % static_cast<std::size_t>(cols)) * static_cast<std::size_t>(rows) +
                            k / static_cast<std::size_t>(cols)
                      : k;
        dst[at] = v;
      }
    } catch (const json::exception& e) {
      corrupt(weights_path, "tensor " + name + ": " + e.what());
    }
  };
  auto& p = net.params();
  for (std::size_t l = 0; l < p.weights.size(); ++l) {
    read(weight_name(l), static_cast<long>(p.weights[l].rows()),
         static_cast<long>(p.weights[l].cols()), p.weights[l].data(), true);
    read(bias_name(l), static_cast<long>(p.biases[l].size()), 0, p.biases[l].data(), false);
  }
  return {std::move(net), std::move(info)};
}

}  // namespace tsd::modelio
