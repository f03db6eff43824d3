#include "tables.hpp"

#include "common/files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace results {
namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Complete lines of a file after its header (a last line without its newline was cut short).
std::vector<std::string> complete_lines(const std::string& path, const char* header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t nl; (nl = text.find('\n', begin)) != std::string::npos; begin = nl + 1) {
    lines.push_back(text.substr(begin, nl - begin));
  }
  if (lines.empty()) return {};
  if (lines.front() != header) throw ResultsError(path + ": not a results file of this version (header differs)");
  lines.erase(lines.begin());
  return lines;
}

/// Reads the fields of one row in order.
class Row {
 public:
  explicit Row(const std::string& line) : fields_(split(line)) {}
  std::size_t size() const { return fields_.size(); }
  double real() { return std::stod(fields_.at(next_++)); }
  std::int64_t integer() { return std::stoll(fields_.at(next_++)); }
  std::uint64_t unsigned_integer() { return std::stoull(fields_.at(next_++)); }
  bool flag() { return fields_.at(next_++) == "1"; }

 private:
  std::vector<std::string> fields_;
  std::size_t next_ = 0;
};

}  // namespace

std::string impact_row(const ImpactRecord& r) {
  const auto& o = r.outcome;
  return std::to_string(r.id) + "," + std::to_string(r.bed) + "," + std::to_string(r.packing) + "," + num(r.fr) + "," + num(r.theta_deg) + "," + num(r.co) + "," + num(r.omega) + "," +
         num(r.x) + "," + std::to_string(r.seed) + "," + (o.rebound ? "1" : "0") + "," + num(o.e) + "," + num(o.e_z) +
         "," + num(o.rebound_angle_deg) + "," + std::to_string(o.ejecta.size()) + "," + num(o.end_time) + "," +
         (o.ended_early ? "1" : "0");
}

std::string ejecta_rows(const ImpactRecord& r) {
  std::string out;
  for (const auto& e : r.outcome.ejecta) {
    out += std::to_string(r.id) + "," + std::to_string(e.grain) + "," + num(e.vx) + "," + num(e.vz) + "," +
           num(e.speed) + "," + num(e.angle_deg) + "," + num(e.launch_time) + "\n";
  }
  return out;
}

std::vector<ImpactRecord> read_results(const std::string& folder) {
  std::map<std::int64_t, ImpactRecord> by_id;
  std::map<std::int64_t, std::size_t> expected_ejecta;
  for (const std::string& line : complete_lines(folder + "/impacts.csv", impacts_header)) {
    Row f(line);
    if (f.size() != 16) continue;  // a torn line
    ImpactRecord r;  // the columns of impacts_header, in order
    r.id = f.integer();
    r.bed = f.unsigned_integer();
    r.packing = f.unsigned_integer();
    r.fr = f.real();
    r.theta_deg = f.real();
    r.co = f.real();
    r.omega = f.real();
    r.x = f.real();
    r.seed = f.unsigned_integer();
    r.outcome.rebound = f.flag();
    r.outcome.e = f.real();
    r.outcome.e_z = f.real();
    r.outcome.rebound_angle_deg = f.real();
    expected_ejecta[r.id] = f.unsigned_integer();
    r.outcome.end_time = f.real();
    r.outcome.ended_early = f.flag();
    by_id[r.id] = r;
  }
  for (const std::string& line : complete_lines(folder + "/ejecta.csv", ejecta_header)) {
    Row f(line);
    if (f.size() != 7) continue;
    const auto it = by_id.find(f.integer());
    if (it == by_id.end()) continue;  // its impact row never made it: the impact will be run again
    Ejectum e;  // the columns of ejecta_header, in order
    e.grain = f.unsigned_integer();
    e.vx = f.real();
    e.vz = f.real();
    e.speed = f.real();
    e.angle_deg = f.real();
    e.launch_time = f.real();
    it->second.outcome.ejecta.push_back(e);
  }
  std::vector<ImpactRecord> out;
  for (auto& [id, r] : by_id) {
    // An impact whose ejecta rows are not all there is incomplete (ejecta are written first, so this
    // only happens if the files were edited): drop it so that it runs again.
    if (r.outcome.ejecta.size() == expected_ejecta[id]) out.push_back(std::move(r));
  }
  return out;
}

void write_results(const std::string& folder, std::vector<ImpactRecord> records) {
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  std::string impacts = std::string(impacts_header) + "\n", ejecta = std::string(ejecta_header) + "\n";
  for (const auto& r : records) {
    impacts += impact_row(r) + "\n";
    ejecta += ejecta_rows(r);
  }
  common::write_atomically(folder + "/ejecta.csv", ejecta);
  common::write_atomically(folder + "/impacts.csv", impacts);
}

}  // namespace results
