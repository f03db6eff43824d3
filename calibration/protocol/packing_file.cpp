#include "packing_file.hpp"

#include "common/files.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace protocol {
namespace {

constexpr const char* magic = "splash-dem-packing 1";

std::string hex(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

/// The named doubles of a packing, in file order: one list for writing and reading.
template <typename P>
auto fields(P& p) {
  return std::vector<std::pair<const char*, decltype(&p.dem.k_n)>>{
      {"dem.k_n", &p.dem.k_n},
      {"dem.e_n", &p.dem.e_n},
      {"dem.mu", &p.dem.mu},
      {"dem.gamma_t_ratio", &p.dem.gamma_t_ratio},
      {"dem.dt", &p.dem.dt},
      {"dem.gravity", &p.dem.gravity},
      {"dem.density", &p.dem.density},
      {"dem.surface_tension", &p.dem.surface_tension},
      {"dem.bridge_volume", &p.dem.bridge_volume},
      {"dem.skin", &p.dem.skin},
      {"dem.max_overlap", &p.dem.max_overlap},
      {"spec.width", &p.spec.width},
      {"spec.fill_height", &p.spec.fill_height},
      {"spec.wall_diameter", &p.spec.wall_diameter},
      {"spec.min_diameter", &p.spec.min_diameter},
      {"spec.max_diameter", &p.spec.max_diameter},
      {"spec.rest_energy", &p.spec.rest_energy},
      {"spec.max_time", &p.spec.max_time},
      {"cohesion.co", &p.cohesion.co},
      {"cohesion.omega", &p.cohesion.omega},
      {"cohesion.density_ratio", &p.cohesion.density_ratio},
      {"cohesion.bridges_per_grain", &p.cohesion.bridges_per_grain},
      {"relax_time", &p.relax_time},
  };
}

class Reader {
 public:
  /// `consumed` lines were already read (the magic line).
  Reader(std::istream& in, std::string path, int consumed) : in_(in), path_(std::move(path)), line_(consumed) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw dem::Error(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  std::istringstream next() {
    std::string text;
    do {
      if (!std::getline(in_, text)) fail("unexpected end of file");
      ++line_;
    } while (text.empty() || text[0] == '#');
    return std::istringstream(text);
  }
  double number(std::istringstream& s) {
    std::string word;
    if (!(s >> word)) fail("expected a number");
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') fail("'" + word + "' is not a number");
    return x;
  }
  std::size_t count(std::istringstream& s, const char* keyword) {
    std::string word;
    long long n = -1;
    if (!(s >> word >> n) || word != keyword || n < 0) fail(std::string("expected '") + keyword + " COUNT'");
    return static_cast<std::size_t>(n);
  }

 private:
  std::istream& in_;
  std::string path_;
  int line_;
};

void write_packing(const Packing& packing, std::ostream& out) {
  out << magic << "\n";
  out << "# grains: " << packing.grains.size() << ", bridges: " << packing.bridges.size()
      << ", seed: " << packing.spec.seed << "; doubles are C99 hex floats (exact)\n";
  out << "seed " << packing.spec.seed << " " << packing.spec.grains << "\n";
  for (const auto& [name, ptr] : fields(packing)) out << name << " " << hex(*ptr) << "\n";
  out << "grains " << packing.grains.size() << "\n";
  for (const auto& g : packing.grains) {
    out << hex(g.x) << " " << hex(g.z) << " " << hex(g.vx) << " " << hex(g.vz) << " " << hex(g.w) << " "
        << hex(g.diameter) << " " << (g.fixed ? 1 : 0) << "\n";
  }
  out << "bridges " << packing.bridges.size() << "\n";
  for (const auto& [i, j] : packing.bridges) out << i << " " << j << "\n";
  out << "end\n";
}

Packing read_packing(std::istream& in, const std::string& path) {
  Reader r(in, path, 1);
  Packing p;
  {
    std::string first;
    std::getline(in, first);
    if (first != magic) {
      throw dem::Error(path + ":1: not a packing file of this version (expected '" + std::string(magic) + "')");
    }
  }
  {
    auto s = r.next();
    std::string word;
    if (!(s >> word >> p.spec.seed >> p.spec.grains) || word != "seed") r.fail("expected 'seed SEED GRAINS'");
  }
  for (auto& [name, ptr] : fields(p)) {
    auto s = r.next();
    std::string word;
    s >> word;
    if (word != name) r.fail("expected '" + std::string(name) + "', found '" + word + "'");
    *ptr = r.number(s);
  }
  {
    auto s = r.next();
    const std::size_t n = r.count(s, "grains");
    p.grains.resize(n);
    for (auto& g : p.grains) {
      auto row = r.next();
      g.x = r.number(row);
      g.z = r.number(row);
      g.vx = r.number(row);
      g.vz = r.number(row);
      g.w = r.number(row);
      g.diameter = r.number(row);
      g.fixed = r.number(row) != 0.0;
    }
  }
  {
    auto s = r.next();
    const std::size_t n = r.count(s, "bridges");
    p.bridges.resize(n);
    for (auto& [i, j] : p.bridges) {
      auto row = r.next();
      if (!(row >> i >> j) || i >= j || j >= p.grains.size()) r.fail("expected a bridge 'I J' with I < J < grains");
    }
  }
  auto s = r.next();
  std::string word;
  if (!(s >> word) || word != "end") r.fail("expected 'end'");
  return p;
}

}  // namespace

void save_packing(const Packing& packing, const std::string& path) {
  common::write_atomically(path, packing_text(packing));
}

Packing load_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw dem::Error("cannot open the packing file " + path);
  return read_packing(in, path);
}

std::string packing_text(const Packing& packing) {
  std::ostringstream out;
  write_packing(packing, out);
  return out.str();
}

Packing parse_packing(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_packing(in, name);
}

std::string recipe_identity(const Packing& recipe) {
  std::string text = "seed " + std::to_string(recipe.spec.seed) + " grains " + std::to_string(recipe.spec.grains);
  for (const auto& [name, ptr] : fields(recipe)) {
    if (ptr != &recipe.relax_time) text += std::string(" ") + name + " " + hex(*ptr);
  }
  return text;
}

}  // namespace protocol
