#include "tagmesh/segmentation/CsvTable.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace tagmesh {
namespace {

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
    return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line, char sep)
{
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep))
    out.push_back(trim(cell));
  if (!line.empty() && line.back() == sep)
    out.emplace_back();
  return out;
}

} // namespace

CsvTable CsvTable::read(const std::filesystem::path& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path.string() + ": no such table file");
  std::ifstream in(path);
  if (!in)
    throw Error(path.string() + ": cannot open table (permission denied?)");
  CsvTable t;
  t.source_ = path.string();
  std::string line;
  std::size_t lineNo = 0;
  char sep = ',';
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty())
      continue;
    if (t.header_.empty()) {
      if (line.find(',') == std::string::npos && line.find('\t') != std::string::npos)
        sep = '\t';
      t.header_ = split(line, sep);
      continue;
    }
    auto cells = split(line, sep);
    if (cells.size() != t.header_.size())
      throw Error(path.string() + ":" + std::to_string(lineNo) + ": expected " +
                  std::to_string(t.header_.size()) + " columns, found " + std::to_string(cells.size()));
    t.rows_.push_back(std::move(cells));
  }
  if (t.header_.empty())
    throw Error(path.string() + ": empty table (expected a header row)");
  return t;
}

std::string CsvTable::toString() const
{
  std::string out;
  auto put = [&out](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i)
        out += ',';
      out += cells[i];
    }
    out += '\n';
  };
  put(header_);
  for (const auto& r : rows_)
    put(r);
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const { writeFileAtomically(path, toString()); }

bool CsvTable::hasColumn(const std::string& name) const
{
  for (const auto& h : header_)
    if (h == name)
      return true;
  return false;
}

std::size_t CsvTable::column(const std::string& name) const
{
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name)
      return i;
  throw Error(source_ + ": missing column '" + name + "'");
}

std::string CsvTable::where(std::size_t row, std::size_t col) const
{
  return source_ + ": row " + std::to_string(row + 1) + ", column '" + header_[col] + "'";
}

double CsvTable::number(std::size_t row, std::size_t col) const
{
  const std::string& s = rows_[row][col];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(where(row, col) + ": expected a finite number, found '" + s + "'");
  return v;
}

double CsvTable::weight(std::size_t row, std::size_t col) const
{
  const double w = number(row, col);
  if (!(w > 0) || w > 1e3)
    throw Error(where(row, col) + ": " + formatNumber(w) + " is not a weight (a positive number, at most 1000)");
  return w;
}

long CsvTable::integer(std::size_t row, std::size_t col) const
{
  const std::string& s = rows_[row][col];
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE)
    throw Error(where(row, col) + ": expected an integer, found '" + s + "'");
  return v;
}

int CsvTable::smallInteger(std::size_t row, std::size_t col) const
{
  const long v = integer(row, col);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw Error(where(row, col) + ": " + rows_[row][col] + " is out of range");
  return static_cast<int>(v);
}

void CsvTable::addRow(std::vector<std::string> row)
{
  if (row.size() != header_.size())
    throw std::logic_error("CsvTable::addRow: row size does not match header");
  rows_.push_back(std::move(row));
}

std::string formatNumber(double value, int decimals)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  if (buf[0] == '-' && std::strtod(buf, nullptr) == 0.0)
    return std::string(buf + 1); // no "-0.000000"
  return buf;
}

} // namespace tagmesh
