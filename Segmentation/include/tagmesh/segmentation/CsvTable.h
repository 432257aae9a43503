#pragma once
// CSV tables with a header row, the format of every file between the stages.
// Readers accept extra columns and any column order; errors name file, line and column.
#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh {

class CsvTable {
public:
  CsvTable() = default;
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

  /// Reads a comma- (or tab-) separated table; throws Error on a missing or malformed file.
  static CsvTable read(const std::filesystem::path& path);
  /// Writes atomically (temporary name, then rename).
  void write(const std::filesystem::path& path) const;
  std::string toString() const;

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rowCount() const { return rows_.size(); }
  bool hasColumn(const std::string& name) const;
  /// Index of a column; throws Error naming the file and the missing column.
  std::size_t column(const std::string& name) const;

  const std::string& text(std::size_t row, std::size_t col) const { return rows_[row][col]; }
  /// Parses a finite number; throws Error naming file, line and column otherwise.
  double number(std::size_t row, std::size_t col) const;
  long integer(std::size_t row, std::size_t col) const;
  /// An integer that fits an int (frames, indices): larger values are refused, not wrapped.
  int smallInteger(std::size_t row, std::size_t col) const;
  /// A point's or landmark's weight: a positive number, at most 1000; throws Error naming
  /// file, line and column otherwise.
  double weight(std::size_t row, std::size_t col) const;

  void addRow(std::vector<std::string> row);
  const std::string& source() const { return source_; }

private:
  std::string where(std::size_t row, std::size_t col) const;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::string source_ = "table";
};

/// Fixed-point text for a coordinate (6 decimals: 1 nm, deterministic).
std::string formatNumber(double value, int decimals = 6);

} // namespace tagmesh
