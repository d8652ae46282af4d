// `fsq table2`: Table II of the paper as measured numbers (lib/fsq/paper/table2.hpp), written to
// OUT_DIR/table2.md and OUT_DIR/table2.json; the Markdown (or with --json the JSON) on stdout.
#pragma once

#include <string>

namespace fsq_app {

struct Table2Options {
  bool json = false;
  std::string out_dir = "reference_data";  ///< also where table1.json is read from, if it exists
  int threads = 0;                         ///< OpenMP threads, 0: its default
  int kronrod = 61;                        ///< points of the outer Kronrod rule per direction
  bool nested = false;                     ///< C and D nested on the rectangle too
};

/// 0 on success, 1 (with a message on stderr) when a file cannot be written.
int run_table2(const Table2Options& opt);

}  // namespace fsq_app
