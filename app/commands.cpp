#include "commands.hpp"

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "bench.hpp"
#include "drpack/analysis/packing.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/deck.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/io/results.hpp"
#include "drpack/io/specimen_file.hpp"
#include "drpack/pipeline/pipeline.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack::cli {

namespace {

struct Options {
  std::string case_file, out_dir = "drpack-out", file, format, output, grading_csv, engine;
  double mu = 0.0, dr = -1.0;
  int threads = 0, bench_threads = 1, steps = 20000;
  double bench_time_step = 1.0e-6, bench_platen_kpa = 0.0;
  int tile = 1;
  bool json = false;
  std::string packing;
} opt;

Pipeline make_pipeline() {
  CaseOverrides overrides;
  if (!opt.engine.empty()) overrides["engine.backend"] = opt.engine;
  CaseConfig c = read_case_file(opt.case_file, overrides);
  if (opt.threads > 0) c.threads = opt.threads;
  return Pipeline(std::move(c), read_case_text(opt.case_file), opt.out_dir);
}

void add_case(CLI::App* cmd) {
  cmd->add_option("case", opt.case_file, "case file (TOML)")->required();
  cmd->add_option("-o,--out", opt.out_dir, "output directory (reused and resumed)");
  cmd->add_option("--threads", opt.threads, "OpenMP threads (default: the case's, else all cores)");
  cmd->add_option("--engine", opt.engine, "who runs the stages, as engine.backend (default: the case's)")
      ->check(CLI::IsMember({"drpack", "lammps"}));
}

void analyze_file() {
  const SpecimenFile f = read_specimen_file(opt.file);
  AnalysisSettings a;
  if (!opt.case_file.empty()) a = read_case_file(opt.case_file).analysis;
  const PackingAnalysis p = analyze_packing(f.data.position, f.data.radius, a, {f.data.box, f.platen});
  std::cout << analysis_json(p, {a, f.data.density}, f.data.radius.size()).dump(2) << "\n";
}

// A deck needs what only a state file has: the laws, the time step and the platen.
void export_deck(DeckFormat format) {
  if (std::filesystem::path(opt.file).extension() != ".drpk")
    throw InputError("--format",
                     fmt::format("{} needs a drpack state file (.drpk), which carries the contact laws "
                                 "and the platen; {} is not one",
                                 deck_format_name(format), opt.file));
  const SpecimenFile f = read_specimen_file(opt.file);
  const Checkpoint c = read_checkpoint(opt.file);
  const Deck deck =
      deck_of_state(c.specimen, f.data.box, f.data.density, fmt::format("{} ({})", opt.file, c.stage));
  const std::string dir =
      opt.output.empty()
          ? std::filesystem::path(opt.file).replace_extension("").string() + "_" + deck_format_name(format)
          : opt.output;
  spdlog::info("wrote {} and its specimen ({} spheres)", write_deck(dir, deck, format),
               deck.specimen.radius.size());
}

void export_file() {
  if (const auto deck = parse_deck_format(opt.format)) return export_deck(*deck);
  SpecimenData d = read_specimen_file(opt.file).data;
  d.cn_gap = AnalysisSettings{}.cn_tolerance_dmin * 2.0 * *std::min_element(d.radius.begin(), d.radius.end());
  d.coordination = contact_counts(d.position, d.radius, d.cn_gap);
  const ExportFormat f = parse_export_format(opt.format);
  std::string out = opt.output;
  if (out.empty()) out = std::filesystem::path(opt.file).replace_extension(extension(f)).string();
  write_specimen(out, d, f);
  spdlog::info("wrote {} ({} spheres)", out, d.radius.size());
}

}  // namespace

void register_commands(CLI::App& app) {
  add_case(app.add_subcommand("run", "the whole pipeline the case asks for"));
  add_case(app.add_subcommand("generate", "place the graded spheres and deposit them (the loose state)"));
  add_case(app.add_subcommand("deposit", "the loose state (generate + gravity deposition)"));
  auto* compact = app.add_subcommand("compact", "quasi-vibration compaction of the loose state at one mu_c");
  add_case(compact);
  compact->add_option("--mu", opt.mu, "inter-particle friction during compaction")
      ->required()
      ->check(CLI::NonNegativeNumber);
  add_case(app.add_subcommand("vibrate", "vibration-table compaction of the loose state"));
  add_case(app.add_subcommand("densest", "the densest state, n_min, as densest.method says"));
  add_case(app.add_subcommand("calibrate", "the mu_c sweep and the n(mu_c), CN(mu_c) fits"));
  auto* target = app.add_subcommand("target", "a specimen at a requested relative density (closed loop)");
  add_case(target);
  target->add_option("--dr", opt.dr, "relative density in [0, 1]")->required();
  auto* analyze = app.add_subcommand("analyze", "porosity, CN, REV and CN-size of a specimen file");
  analyze->add_option("file", opt.file, "specimen (.drpk, .csv, .data, .txt)")->required();
  analyze->add_option("--case", opt.case_file, "take the measurement spheres from this case file");
  auto* exp = app.add_subcommand("export", "convert a specimen file");
  exp->add_option("file", opt.file, "specimen (.drpk, .csv, .data, .txt)")->required();
  exp->add_option(
         "--format", opt.format,
         "csv | vtp | lammps | yade, or a ready-to-run deck (from a .drpk): lammps-deck | liggghts-deck | "
         "yade-script | pfc")
      ->required();
  exp->add_option("-o,--output", opt.output, "output path, a folder for a deck (default: beside the input)");
  auto* bench = app.add_subcommand("bench", "engine throughput on a settled packing");
  bench->add_option("--threads", opt.bench_threads, "OpenMP threads (default 1)");
  bench->add_option("--steps", opt.steps, "steps to time")->default_val(20000);
  bench->add_option("--packing", opt.packing, "settled packing (.csv x,y,z,r in m, or .drpk)")->required();
  bench->add_option("--time-step", opt.bench_time_step, "time step, s (default: the peers' 1e-6)");
  bench->add_option("--tile", opt.tile, "lay N x N copies of the packing side by side (default 1)");
  bench->add_flag("--json", opt.json, "print one JSON object");
  bench->add_option("--platen-kpa", opt.bench_platen_kpa,
                    "a servo platen on the bed at this stress, as QVC's (default 0: none)");
  bench->add_option("--engine", opt.engine, "drpack (default) or lammps (under mpirun: its ranks)")
      ->check(CLI::IsMember({"drpack", "lammps"}));
  app.add_subcommand("config-reference", "print every case-file key as a Markdown table");
  app.add_subcommand("results-reference", "print every key of summary.json and result.json as Markdown");
}

void dispatch(const CLI::App& app) {
  const std::string name = app.get_subcommands().front()->get_name();
  if (name == "analyze") return analyze_file();
  if (name == "export") return export_file();
  if (name == "config-reference") {
    std::cout << case_config_reference();
    return;
  }
  if (name == "results-reference") {
    std::cout << results_reference();
    return;
  }
  if (name == "bench")
    return run_bench({opt.packing, opt.bench_threads, opt.steps, opt.bench_time_step, opt.tile, opt.json,
                      opt.engine.empty() ? engine_name(EngineKind::drpack) : opt.engine,
                      opt.bench_platen_kpa * units::kPa});
  if (name == "target" && !(opt.dr >= 0.0 && opt.dr <= 1.0))
    throw InputError("--dr", fmt::format("must be in [0, 1], got {}", opt.dr));
  Pipeline p = make_pipeline();
  if (name == "run") return p.run_all();
  if (name == "generate" || name == "deposit") {
    p.loose();
    return;
  }
  if (name == "compact") {
    p.compact(opt.mu);
    return;
  }
  if (name == "vibrate") {
    p.vibrate();
    return;
  }
  if (name == "densest") {
    p.densest(p.compact(0.0));
    return;
  }
  if (name == "calibrate") {
    const auto fits = p.calibrate(p.sweep());
    spdlog::info("n = {:.4f} - {:.4f} exp(-{:.3f} mu_c), R2 {:.4f}", fits.porosity.a, -fits.porosity.b,
                 -fits.porosity.c, fits.porosity.r2);
    return;
  }
  if (name == "target") {
    p.target(opt.dr);
    return;
  }
}

}  // namespace drpack::cli
