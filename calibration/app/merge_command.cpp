#include "commands.hpp"

#include "campaign/runner.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace calibrate {

void add_merge_command(CLI::App& app, int& status) {
  struct Options {
    std::string campaign;
    int parts = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the complete parts of a campaign run with --part K/N");
  cmd->add_option("CAMPAIGN", o->campaign, "Campaign file")->required();
  cmd->add_option("--parts", o->parts, "N, the number of parts")->required()->check(CLI::Range(1, 1000000));
  cmd->callback([o, &status] {
    const campaign::CampaignSpec spec = campaign::load_campaign(o->campaign);
    const std::size_t n = campaign::merge_parts(spec, o->parts);
    std::cerr << spec.name << ": merged " << o->parts << " parts, " << n << " impacts, into " << spec.output << "\n";
    status = 0;
  });
}

}  // namespace calibrate
