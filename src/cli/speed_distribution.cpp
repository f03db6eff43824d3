#include "speed_distribution.hpp"

#include "sweep.hpp"
#include "validate.hpp"  // format_number: the shortest text that reads back to the same double

#include <splash/errors.hpp>

#include <limits>

namespace splash::cli {

std::vector<LabelledSpeeds> parse_speeds(const std::string& text) {
  std::vector<std::string> fields;
  for (std::size_t start = 0;;) {
    const auto colon = text.find(':', start);
    fields.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  const std::string family = fields.front();
  std::vector<std::vector<double>> values;  // each parameter's list (fields hold no ':', so no ranges)
  for (std::size_t i = 1; i < fields.size(); ++i) values.push_back(parse_sweep(fields[i], "--fr-distribution"));
  const std::size_t n = family == "exponential" ? 1 : 2;
  if (family != "lognormal" && family != "truncated_normal" && family != "exponential") {
    throw Error("--fr-distribution " + text + ": unknown family '" + family +
                "' (expected lognormal:MU:SIGMA, truncated_normal:MU:SIGMA or exponential:MEAN)");
  }
  if (values.size() != n) {
    throw Error("--fr-distribution " + text + ": " + family + " takes " + std::to_string(n) + " parameter" +
                (n > 1 ? "s" : "") + " after the family, separated by ':' (each a number or a comma list)");
  }
  const auto make = [&](double a, double b) -> ImpactSpeeds {
    if (family == "lognormal") return LogNormal{a, b};
    if (family == "truncated_normal") return TruncatedNormal{a, b, 0.0, std::numeric_limits<double>::infinity()};
    return Exponential{a};
  };
  if (static_cast<double>(values[0].size()) * static_cast<double>(values.back().size()) > 1e6) {
    throw Error("--fr-distribution " + text + ": the lists combine into more than 1,000,000 distributions");
  }
  std::vector<LabelledSpeeds> out;
  for (double a : values[0]) {
    for (double b : n == 2 ? values[1] : std::vector<double>{0.0}) {
      // Appended piece by piece: GCC 12 misreads "literal" + temporary as an overlapping copy (-Wrestrict).
      std::string label = family;
      label += ':';
      label += detail::format_number(a);
      if (n == 2) {
        label += ':';
        label += detail::format_number(b);
      }
      out.push_back({std::move(label), make(a, b)});
    }
  }
  return out;
}

}  // namespace splash::cli
