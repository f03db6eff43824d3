#include "packings.hpp"

#include "messages.hpp"

#include "protocol/packing_file.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace cluster {

using campaign::CampaignSpec;
using protocol::Packing;

namespace {

/// Rank `rank`'s packing `packing` (made or loaded there) to every rank.
void share(std::optional<Packing>& packing, int root, int rank, const std::string& name) {
  std::string text = rank == root ? protocol::packing_text(*packing) : std::string();
  broadcast_text(text, root);
  if (rank != root) packing = protocol::parse_packing(text, name + " from rank " + std::to_string(root));
}

/// The beds' dry pours, each once: the beds that share one (their packing seed) name it by its index.
struct DryPours {
  std::vector<std::size_t> of_bed;     ///< per bed, its pour's index (beds with nothing to run: none)
  std::vector<std::size_t> first_bed;  ///< per pour, the first bed poured from it
  std::vector<char> to_pour;           ///< per pour, whether a bed needs it poured
  std::vector<char> to_load;           ///< per pour, whether rank 0 loads it (a bed settles from it)
};

DryPours dry_pours(const CampaignSpec& spec, const std::string& state) {
  DryPours pours;
  pours.of_bed.assign(spec.beds.size(), 0);
  std::vector<std::string> paths;
  for (std::size_t b = 0; b < spec.beds.size(); ++b) {
    if (state[b] == '-') continue;
    const campaign::PackingPaths p = campaign::packing_paths(spec, b);
    std::size_t k = 0;
    while (k < paths.size() && paths[k] != p.dry) ++k;
    if (k == paths.size()) {
      paths.push_back(p.dry);
      pours.first_bed.push_back(b);
      pours.to_pour.push_back(0);
      pours.to_load.push_back(0);
    }
    pours.of_bed[b] = k;
    if (state[b] == 'p') pours.to_pour[k] = 1;
    if (state[b] == 'd' || (state[b] == 'c' && p.settled.empty())) pours.to_load[k] = 1;
  }
  for (std::size_t k = 0; k < pours.to_pour.size(); ++k) pours.to_load[k] = pours.to_load[k] && !pours.to_pour[k];
  return pours;
}

}  // namespace

std::string cache_state(const CampaignSpec& spec, const std::vector<campaign::ImpactTask>& pending) {
  std::string state(spec.beds.size(), '-');
  for (const auto& t : pending) {
    if (state[t.bed] != '-') continue;
    const campaign::PackingPaths p = campaign::packing_paths(spec, t.bed);
    const bool dry = std::filesystem::exists(p.dry);
    state[t.bed] = (p.settled.empty() ? dry : std::filesystem::exists(p.settled)) ? 'c' : dry ? 'd' : 'p';
  }
  if (state.find_first_of("dp") != std::string::npos) campaign::require_writable_cache(spec);
  return state;
}

campaign::BedPackings make_packings_on_ranks(int rank, int ranks, const CampaignSpec& spec, const std::string& state,
                                             const std::function<void(const std::string&)>& log) {
  const auto started = std::chrono::steady_clock::now();
  const bool root = rank == 0;
  const DryPours pours = dry_pours(spec, state);
  int next_maker = 0;  // the same sequence on every rank: pours, then settlings
  auto maker = [&] { return next_maker++ % ranks; };
  std::size_t made = 0;

  // The dry pours, each by its maker, or loaded by rank 0, then shared.
  std::vector<std::optional<Packing>> dry(pours.first_bed.size());
  std::vector<int> dry_root(dry.size(), 0);
  for (std::size_t k = 0; k < dry.size(); ++k) {
    const std::size_t bed = pours.first_bed[k];
    if (pours.to_pour[k]) {
      dry_root[k] = maker();
      if (dry_root[k] == rank) dry[k] = campaign::pour_packing(spec, bed);
      ++made;
    } else if (pours.to_load[k] && root) {
      dry[k] = protocol::load_packing(campaign::packing_paths(spec, bed).dry);
    }
  }
  for (std::size_t k = 0; k < dry.size(); ++k) {
    if (!pours.to_pour[k] && !pours.to_load[k]) continue;
    share(dry[k], dry_root[k], rank, "the dry packing of bed " + std::to_string(pours.first_bed[k] + 1));
    if (root && pours.to_pour[k]) protocol::save_packing(*dry[k], campaign::packing_paths(spec, pours.first_bed[k]).dry);
  }

  // Each bed: its dry pour itself, or settled from it by its maker, or loaded by rank 0; then shared.
  campaign::BedPackings beds(spec.beds.size());
  std::vector<int> bed_root(beds.size(), 0);
  for (std::size_t b = 0; b < beds.size(); ++b) {
    if (state[b] == '-') continue;
    const campaign::PackingPaths p = campaign::packing_paths(spec, b);
    if (p.settled.empty()) {
      beds[b] = dry[pours.of_bed[b]];
    } else if (state[b] == 'c') {
      if (root) beds[b] = protocol::load_packing(p.settled);
    } else {
      bed_root[b] = maker();
      if (bed_root[b] == rank) beds[b] = campaign::settle_packing(spec, b, *dry[pours.of_bed[b]]);
      ++made;
    }
  }
  for (std::size_t b = 0; b < beds.size(); ++b) {
    if (state[b] == '-') continue;
    const campaign::PackingPaths p = campaign::packing_paths(spec, b);
    if (p.settled.empty()) continue;
    share(beds[b], bed_root[b], rank, "the packing of bed " + std::to_string(b + 1));
    if (root && state[b] != 'c') protocol::save_packing(*beds[b], p.settled);
  }
  if (log && made > 0) {
    char line[200];
    std::snprintf(line, sizeof line, "packing: %zu pours and settlings made on %d ranks in %.0f s, cached in %s", made,
                  ranks, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                  spec.packing_cache.c_str());
    log(line);
  }
  return beds;
}

}  // namespace cluster
