#include "fsq_table2.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsq/paper/table2.hpp"

namespace fsq_app {

int run_table2(const Table2Options& opt) try {
  namespace fs = std::filesystem;
  fsq::Table2Config config;
  config.table1_json = (fs::path(opt.out_dir) / "table1.json").string();
  config.threads = opt.threads;
  config.kronrod = opt.kronrod;
  config.nested_polygon = opt.nested;
  // progress on stderr when it is a terminal (a --nested run is long)
  if (isatty(fileno(stderr)) != 0)
    config.progress = [](const std::string& integral, std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\rfsq table2: %s: %zu / %zu nodes%s", integral.c_str(), done, total,
                   done == total ? "\n" : "");
    };
  const auto t0 = std::chrono::steady_clock::now();
  const fsq::Table2 table = fsq::compute_table2(config);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string json_text = fsq::to_json(table).dump(1) + "\n", md = fsq::to_markdown(table);
  fs::create_directories(opt.out_dir);
  // each file written whole under a temporary name, then renamed onto its own
  for (const auto& [name, text] :
       {std::pair{"table2.json", &json_text}, std::pair{"table2.md", &md}}) {
    const fs::path target = fs::path(opt.out_dir) / name, partial = target.string() + ".tmp";
    std::ofstream(partial, std::ios::binary) << *text;
    if (fs::file_size(partial) != text->size())
      throw std::runtime_error("cannot write '" + partial.string() + "'");
    fs::rename(partial, target);
  }
  std::cout << (opt.json ? json_text : md) << std::flush;
  std::size_t nodes = 0;
  for (const auto& d : table.domains) nodes += d.nodes;
  std::fprintf(stderr, "fsq table2: %s/table2.{md,json}, %zu oracle evaluations in %.1f s\n",
               opt.out_dir.c_str(), nodes, seconds);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "fsq table2: %s\n", e.what());
  return 1;
}

}  // namespace fsq_app
