// `fsq table1`: Table I of the paper as measured numbers (lib/fsq/paper/table1.hpp), written
// to OUT_DIR/table1.md and OUT_DIR/table1.json and printed as Markdown (or JSON with --json).
#pragma once

#include <string>

namespace fsq_app {

struct Table1Options {
  bool json = false;                       ///< print JSON instead of Markdown
  std::string out_dir = "reference_data";  ///< table1.md, table1.json
};

/// 0 on success, 1 when a file cannot be written.
int run_table1(const Table1Options& opt);

}  // namespace fsq_app
