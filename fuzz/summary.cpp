// Fuzz target: the shard summaries `tsdtransport merge` reads (up to three files), merged and
// written back as the summary JSON and the table row.

#include <string>

#include "fuzz_input.hpp"
#include "tsd/transport/report.hpp"

namespace {

void run(const std::vector<std::string>& parts) {
  std::vector<std::string> files;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0 && parts[i].empty()) break;
    files.push_back(tsd::fuzz::scratch_file("shard" + std::to_string(i) + ".json", parts[i]));
  }
  const auto [summary, info] = tsd::transport::merge_summaries(files);
  (void)tsd::transport::summary_json(summary, info);
  (void)tsd::transport::table_row(summary, info);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsd::fuzz::expect_answer(run, tsd::fuzz::split_parts(data, size, 3));
  return 0;
}
