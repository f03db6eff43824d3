// Each bed's packing on every rank of a job, each made once. Rank 0 alone reads and writes the packing
// cache: it says what the cache holds; the pours and settlings still to make are shared out over the
// ranks (round robin, pours first), each broadcast from the rank that made it, and rank 0 caches it.
// A campaign whose 24 packings and 100 wet beds take one process 21 min to make takes 2 ranks about
// half of that, and 24 ranks one pour and about four settlings (docs/cluster.md).
#ifndef CLUSTER_PACKINGS_HPP
#define CLUSTER_PACKINGS_HPP

#include "campaign/execution.hpp"

#include <functional>
#include <string>
#include <vector>

namespace cluster {

/// What rank 0 finds in the cache, a character a bed: '-' no impact of it left to run, 'c' its packing
/// cached, 'd' its dry pour cached and its settling to make, 'p' its pour (and settling) to make.
std::string cache_state(const campaign::CampaignSpec& spec, const std::vector<campaign::ImpactTask>& pending);

/// Collective: every rank passes rank 0's cache_state and gets the packing of every bed it names
/// (rank 0's `log` says what is made where). Throws what a pour or a settling throws, on its rank.
campaign::BedPackings make_packings_on_ranks(int rank, int ranks, const campaign::CampaignSpec& spec,
                                             const std::string& state,
                                             const std::function<void(const std::string&)>& log);

}  // namespace cluster

#endif
