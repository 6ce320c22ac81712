// Time-series CSV: a header of SI-unit column names ("time", "x_p_m", "P_i_Pa", ...) and one row
// of doubles per sample, written atomically through AtomicFile.
//
// Values use std::to_chars' shortest round-trip form: locale-independent, exact when parsed back
// with std::from_chars, and byte-identical for identical doubles (so runs can be diffed).
//
// Formatting is the expensive part (shortest round-trip conversion of every value), so it runs on
// a worker thread, off the simulation's: WriteRow only copies the doubles into a block of
// kRowsPerBlock rows; a full block is handed to the worker, which formats and writes it while the
// caller fills the next one (at most one block in flight, so memory stays bounded).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_file.h"

namespace ahcsim {

class CsvWriter {
 public:
  static constexpr std::size_t kRowsPerBlock = 1024;

  // Opens "<final_path>.partial" and writes the header. `columns` must start with "time"; names
  // must be non-empty and free of commas, quotes and line breaks. Throws std::runtime_error.
  CsvWriter(std::string final_path, std::vector<std::string> columns);
  ~CsvWriter();  // stops the worker; without Commit the partial file is removed
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends one row; values.size() must equal columns().size(). Throws std::runtime_error on a
  // length mismatch, after Commit, or on a write failure (reported by a later call if it happened
  // on the worker).
  void WriteRow(std::span<const double> values);
  // Writes every row, flushes and renames the file into place. Without it the destructor
  // discards the partial file.
  void Commit();

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows_written() const { return rows_written_; }
  const std::string& path() const { return file_.final_path(); }

 private:
  // Hands the filling block to the worker once the previous one is written.
  void Submit();
  // Blocks until the worker has written everything handed to it; rethrows its error.
  void WaitIdle();
  void Work();
  void FormatAndWrite(const std::vector<double>& block);

  AtomicFile file_;
  std::vector<std::string> columns_;
  std::vector<double> filling_;  // rows the caller appends to
  std::size_t rows_written_ = 0;
  bool committed_ = false;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<double> in_flight_;  // the block the worker formats; guarded by mutex_
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::string text_;  // the worker's formatting buffer
  std::thread worker_;
};

}  // namespace ahcsim
