// Shared helpers for the end-to-end tests that run the ahcsim binary (tests/app, tests/render,
// tests/regress): run a command with its output captured, read files, make scratch folders, and
// read a timeseries.csv into columns.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ahcsim::cli_test {

namespace fs = std::filesystem;

struct CliResult {
  int status;
  std::string out, err;
};

inline std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The exit status of a std::system call: the command's, or -1 when a signal ended it.
inline int ExitStatus(int raw) {
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Runs `ahcsim <args>` from the working folder (CTest's: the source folder); stdout and stderr
// captured. CTest runs tests in parallel processes: every file name carries the pid and a counter.
inline CliResult Ahcsim(const std::string& args) {
  static int calls = 0;
  const std::string stem =
      (fs::temp_directory_path() /
       ("ahcsim_cli_io_" + std::to_string(::getpid()) + "_" + std::to_string(calls++)))
          .string();
  const std::string cmd =
      std::string(AHCSIM_BINARY) + " " + args + " >" + stem + ".out 2>" + stem + ".err";
  const int raw = std::system(cmd.c_str());
  CliResult r{ExitStatus(raw), Slurp(stem + ".out"), Slurp(stem + ".err")};
  fs::remove(stem + ".out");
  fs::remove(stem + ".err");
  return r;
}

// An empty scratch path temp/ahcsim_<prefix>_<name>_<pid> (removed if it exists, not created).
inline fs::path FreshDir(const std::string& prefix, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("ahcsim_" + prefix + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// A timeseries.csv (header, then numeric rows) => its columns by name; empty if the file is not
// there.
inline std::map<std::string, std::vector<double>> ReadCsvColumns(const fs::path& csv_path) {
  std::map<std::string, std::vector<double>> columns;
  std::ifstream csv(csv_path);
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) names.push_back(cell);
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    for (const auto& n : names) {
      std::getline(ss, cell, ',');
      columns[n].push_back(std::stod(cell));
    }
  }
  return columns;
}

// A CSV file => its rows of cells, split on commas outside double quotes (a quoted cell, e.g. a
// label holding ", ", stays whole, without its quotes); a trailing comma is an empty cell.
inline std::vector<std::vector<std::string>> CsvRows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (const char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace ahcsim::cli_test
