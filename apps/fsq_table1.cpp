#include "fsq_table1.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsq/paper/table1.hpp"

namespace fsq_app {
namespace {

// Written as PATH.tmp and renamed: an interrupted run leaves the old file.
void save(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string().append(".tmp");
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  std::filesystem::rename(tmp, path);
}

}  // namespace

int run_table1(const Table1Options& opt) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const fsq::table1::Table table = fsq::table1::measure();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string md = fsq::table1::to_markdown(table, "fsq table1");
    const std::string js = fsq::table1::to_json(table).dump(1).append("\n");
    std::filesystem::create_directories(opt.out_dir);
    save(std::filesystem::path(opt.out_dir) / "table1.md", md);
    save(std::filesystem::path(opt.out_dir) / "table1.json", js);
    std::cout << (opt.json ? js : md);
    std::fprintf(stderr, "fsq table1: %zu rows in %.2f s -> %s/table1.{md,json}\n",
                 table.rows.size(), seconds, opt.out_dir.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq table1: %s\n", e.what());
    return 1;
  }
}

}  // namespace fsq_app
