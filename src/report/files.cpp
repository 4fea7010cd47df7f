#include "tremor/report/files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

namespace tremor {

namespace fs = std::filesystem;

namespace {

std::string unique_suffix() {
  std::random_device rd;
  std::ostringstream s;
  s << ::getpid() << "-" << std::hex << rd();
  return s.str();
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path temp = dir / ("." + path.filename().string() + ".tmp-" + unique_suffix());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + temp.string());
    out << content;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temp, ec);
      throw OutputError("cannot write " + path.string() + " (disk full?)");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw OutputError("cannot move " + temp.string() + " to " + path.string());
  }
}

ResultsFolder::ResultsFolder(fs::path target, bool force) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "results/x/" -> "results/x"
  if (fs::exists(target_) && !force)
    throw OutputError(target_.string() + " exists; choose another --out or pass --force to replace it");
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  staging_ = parent / ("." + target_.filename().string() + ".staging-" + unique_suffix());
  fs::create_directories(staging_, ec);
  if (ec) throw OutputError("cannot create " + staging_.string() + ": " + ec.message());
}

ResultsFolder::~ResultsFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void ResultsFolder::write(const std::string& name, const std::string& content) const {
  write_file_atomically(staging_ / name, content);
}

void ResultsFolder::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_)) {
    old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + unique_suffix());
    fs::rename(target_, old, ec);
    if (ec) throw OutputError("cannot move the existing " + target_.string() + " aside: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, target_, ec);
    throw OutputError("cannot move results into " + target_.string());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string format_number(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string csv_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto cell = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + cell(header[i]);
  out += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + cell(r[i]);
    out += "\n";
  }
  return out;
}

}  // namespace tremor
