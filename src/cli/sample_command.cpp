// `splash sample`: splash events drawn from a model's distributions, as CSV or JSON Lines. Events are
// drawn in batches (the same draws as one at a time) and written as they come, so N may exceed memory.
#include "commands.hpp"
#include "impact_options.hpp"
#include "table_writer.hpp"  // csv_provenance_line, json_number

#include "validate.hpp"  // format_number: the shortest text that reads back to the same double

#include <splash/splash.hpp>

#include <CLI/CLI.hpp>

#include <cerrno>
#include <charconv>
#include <cstring>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace splash::cli {
namespace {

struct SampleOptions {
  ImpactOptions impact;
  std::int64_t events = 1;
  std::uint64_t seed = 1;
  std::string format = "csv";
  std::string output;  // events file; empty: stdout
  std::string ejecta;  // ejecta CSV; empty: not written
};

enum class EventFormat { csv, jsonl };

EventFormat parse_event_format(const SampleOptions& o) {
  if (o.format == "csv") return EventFormat::csv;
  if (o.format != "jsonl") throw Error("--format '" + o.format + "': expected csv or jsonl");
  if (!o.ejecta.empty()) {
    throw Error("--ejecta: with --format jsonl every event carries its ejecta (ejecta_vx, ejecta_vz); there is no "
                "separate ejecta file");
  }
  return EventFormat::jsonl;
}

constexpr std::size_t batch_size = 65536;

/// An output file, or stdout for an empty path; errors name the path.
class Output {
 public:
  explicit Output(const std::string& path) : path_(path) {
    if (!path.empty()) {
      file_.open(path, std::ios::binary);
      if (!file_) throw WriteError("cannot write '" + path + "': " + std::strerror(errno));
    }
  }
  std::ostream& stream() { return path_.empty() ? std::cout : file_; }
  void close() {
    stream().flush();
    if (!stream()) throw WriteError("cannot write " + (path_.empty() ? std::string("stdout") : "'" + path_ + "'") + ": " + std::strerror(errno));
  }

 private:
  std::string path_;
  std::ofstream file_;
};

std::string num(double x) { return detail::format_number(x); }

/// The impact an event belongs to, in the units of the output.
struct Impact {
  double fr, theta_deg, co, omega;
};

/// Event i of `batch` as a CSV row, its ejecta as rows of `ejecta` when that file is written.
void write_csv_event(std::ostream& out, std::ostream* ejecta, std::int64_t id, const Impact& impact,
                     const EventBatch& batch, std::size_t i) {
  const bool rebound = batch.rebound[i] != 0;
  const double vx = batch.rebound_vx[i], vz = batch.rebound_vz[i];
  out << id << ',' << num(impact.fr) << ',' << num(impact.theta_deg) << ',' << num(impact.co) << ',' << num(impact.omega)
      << ',' << (rebound ? 1 : 0) << ',' << num(rebound ? std::hypot(vx, vz) / impact.fr : 0.0) << ',' << num(vx) << ','
      << num(vz) << ',' << num(rebound ? degrees(std::atan2(vz, vx)) : 0.0) << ',' << batch.ejecta_count(i) << ','
      << static_cast<int>(batch.energy_limited[i]) << '\n';
  if (!ejecta) return;
  for (auto k = batch.ejecta_begin[i]; k < batch.ejecta_begin[i + 1]; ++k) {
    const double ex = batch.ejecta_vx[k], ez = batch.ejecta_vz[k];
    *ejecta << id << ',' << num(ex) << ',' << num(ez) << ',' << num(std::hypot(ex, ez)) << ','
            << num(degrees(std::atan2(ez, ex))) << '\n';
  }
}

/// Event i of `batch` as one JSON object on one line, its ejecta's velocities as arrays; what a grain
/// that does not rebound has no value for (e, its angle, its velocity) is null.
void write_jsonl_event(std::ostream& out, std::int64_t id, const Impact& impact, const EventBatch& batch, std::size_t i) {
  const bool rebound = batch.rebound[i] != 0;
  const double vx = batch.rebound_vx[i], vz = batch.rebound_vz[i];
  const auto if_rebound = [rebound](double x) { return rebound ? json_number(x) : std::string("null"); };
  out << "{\"event\": " << id << ", \"Fr\": " << json_number(impact.fr) << ", \"theta_deg\": " << json_number(impact.theta_deg)
      << ", \"Co\": " << json_number(impact.co) << ", \"Omega\": " << json_number(impact.omega)
      << ", \"rebound\": " << (rebound ? "true" : "false") << ", \"e\": " << if_rebound(std::hypot(vx, vz) / impact.fr)
      << ", \"rebound_vx\": " << if_rebound(vx) << ", \"rebound_vz\": " << if_rebound(vz)
      << ", \"rebound_angle_deg\": " << if_rebound(degrees(std::atan2(vz, vx))) << ", \"n_ej\": " << batch.ejecta_count(i)
      << ", \"energy_limited\": " << (batch.energy_limited[i] ? "true" : "false");
  for (const auto& [key, v] : {std::pair{"ejecta_vx", &batch.ejecta_vx}, std::pair{"ejecta_vz", &batch.ejecta_vz}}) {
    out << ", \"" << key << "\": [";
    for (auto k = batch.ejecta_begin[i]; k < batch.ejecta_begin[i + 1]; ++k) {
      out << (k > batch.ejecta_begin[i] ? ", " : "") << json_number((*v)[k]);
    }
    out << ']';
  }
  out << "}\n";
}

void run_sample(const SampleOptions& o) {
  if (o.events < 1) throw Error("-n " + std::to_string(o.events) + ": the number of events must be >= 1");
  const EventFormat format = parse_event_format(o);
  const Model model = load_model(o.impact);
  const std::vector<double> frs = froude_numbers(o.impact);
  const std::vector<double> thetas = angles_in_degrees(o.impact);
  const std::vector<double> cos = cohesion_numbers(o.impact);
  const std::vector<double> omegas = liquid_contents(o.impact);

  Output events(o.output);
  std::unique_ptr<Output> ejecta = o.ejecta.empty() ? nullptr : std::make_unique<Output>(o.ejecta);
  bool headers = false;  // written after the first draw, so that a model that cannot sample writes nothing

  Generator g(o.seed);
  EventBatch batch;
  std::vector<double> fr_batch, theta_batch;
  std::int64_t id = 0;
  for (double co : cos) {
    for (double omega : omegas) {
      const Bed bed = model.bed(co, omega);
      for (double theta_deg : thetas) {
        for (double fr : frs) {
          const Impact impact{fr, theta_deg, co, omega};
          for (std::int64_t done = 0; done < o.events;) {
            const auto n = static_cast<std::size_t>(std::min<std::int64_t>(batch_size, o.events - done));
            fr_batch.assign(n, fr);
            theta_batch.assign(n, radians(theta_deg));
            bed.sample(n, fr_batch.data(), theta_batch.data(), g, batch);
            if (!headers && format == EventFormat::csv) {
              events.stream() << csv_provenance_line(model.name())
                              << "event,Fr,theta_deg,Co,Omega,rebound,e,rebound_vx,rebound_vz,rebound_angle_deg,n_ej,"
                                 "energy_limited\n";
              if (ejecta) ejecta->stream() << csv_provenance_line(model.name()) << "event,vx,vz,speed,angle_deg\n";
            }
            headers = true;
            for (std::size_t i = 0; i < n; ++i, ++id) {
              if (format == EventFormat::csv) {
                write_csv_event(events.stream(), ejecta ? &ejecta->stream() : nullptr, id, impact, batch, i);
              } else {
                write_jsonl_event(events.stream(), id, impact, batch, i);
              }
            }
            done += static_cast<std::int64_t>(n);
          }
        }
      }
    }
  }
  events.close();
  if (ejecta) ejecta->close();
}

}  // namespace

void add_sample_command(CLI::App& app) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* sample = app.add_subcommand("sample", "Draw splash events (rebound and ejecta) from a model's distributions");
  sample->footer(
      "Velocities are in units of sqrt(g d), x along the impact's horizontal motion, z up; angles in degrees\n"
      "from the horizontal (above 90: thrown backwards). N events per combination of the impact flags.\n"
      "The same --seed gives the same events wherever libm gives the same values (checked on glibc).\n"
      "Example: splash sample -n 1000 --seed 7 --fr 40 --theta 12 --ejecta ejecta.csv > events.csv");
  add_impact_options(*sample, options->impact);
  sample->add_option("-n,--events", options->events, "Events per impact")->capture_default_str();
  // CLI11 reads "-1" into an unsigned seed as 2^64 - 1, and 2^64 as 2^64 - 1 too: a seed is a whole
  // number in [0, 2^64), and anything else is refused.
  sample->add_option("--seed", options->seed, "Seed of the generator (xoshiro256**), a whole number in [0, 2^64)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& text) {
            std::uint64_t value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            const bool whole = !text.empty() && error == std::errc() && end == text.data() + text.size();
            return whole ? std::string() : "'" + text + "' is not a whole number in [0, 2^64)";
          },
          "", "seed"));
  sample->add_option("--format", options->format,
                     "Events as csv (one row per event, ejecta in --ejecta) or jsonl (one JSON object per line, "
                     "with its ejecta's velocities)")
      ->capture_default_str();
  sample->add_option("-o,--output", options->output, "Events file (default: standard output)");
  sample->add_option("--ejecta", options->ejecta, "Ejecta CSV, one row per ejected grain (default: not written)");
  sample->callback([options] { run_sample(*options); });
}

}  // namespace splash::cli
