#include "drpack/io/specimen_file.hpp"

#include <cmath>
#include <filesystem>

#include "drpack/core/error.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

SpecimenFile read_specimen_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".drpk") {
    Checkpoint c = read_checkpoint(path);
    SpecimenFile s;
    s.data.position = std::move(c.system.particles.position);
    s.data.radius = std::move(c.system.particles.radius);
    // The container from the box walls (the platen or lid bounds it from above).
    for (const Wall& w : c.system.walls) {
      if (w.name == "x+") s.data.box.lx = -w.offset;
      if (w.name == "y+") s.data.box.ly = -w.offset;
      if (w.name == lid_wall || w.name == platen_wall) s.data.box.lz = -w.offset;
      if (w.name == platen_wall) s.platen = -w.offset;
    }
    validate_specimen(s.data, path);
    return s;
  }
  if (ext == ".csv") return {read_specimen(path, ExportFormat::csv), std::nullopt};
  if (ext == ".data") return {read_specimen(path, ExportFormat::lammps), std::nullopt};
  if (ext == ".txt") return {read_specimen(path, ExportFormat::yade), std::nullopt};
  if (ext == ".vtp") return {read_specimen(path, ExportFormat::vtp), std::nullopt};
  throw InputError(path, "unknown specimen type: use .drpk, .csv, .vtp, .data (LAMMPS) or .txt (YADE)");
}

nlohmann::json analysis_report(const PackingAnalysis& p, const AnalysisSettings& settings, bool platen,
                               std::size_t particles) {
  using nlohmann::json;
  const auto or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j = {{"particles", particles},
            {"core",
             {{"porosity", p.core.porosity.value},
              {"standard_error", or_null(p.core.porosity.standard_error)},
              {"cn", p.core.coordination_number},
              {"particles", p.core.particles},
              {"blocks", {p.core.layout.nx, p.core.layout.ny, p.core.layout.nz}},
              {"top", platen ? "platen" : "free surface"}}},
            {"measurement_sphere",
             {{"porosity", p.primary.porosity},
              {"spread", or_null(p.primary_spread)},
              {"cn", p.primary.coordination_number},
              {"particles", p.primary.particles},
              {"mechanical_cn", p.coordination.mechanical},
              {"cn_histogram", p.coordination.histogram}}},
            {"all_particles",
             {{"mean_cn", p.coordination_all.mean}, {"mechanical_cn", p.coordination_all.mechanical}}},
            {"cn_vs_size", {{"a", p.cn_size.a}, {"b", p.cn_size.b}, {"r2", p.cn_size.r2}}}};
  json rev = json::array();
  for (std::size_t k = 0; k < p.rev.size(); ++k)
    rev.push_back({{"diameter_dmax", settings.rev_diameters_dmax[k]},
                   {"porosity", p.rev[k].porosity},
                   {"cn", p.rev[k].coordination_number}});
  j["rev"] = rev;
  for (const auto& [key, layers] :
       {std::pair{"profile_height", &p.height_profile}, {"profile_wall", &p.wall_profile}}) {
    json rows = json::array();
    for (const auto& l : *layers)
      rows.push_back({{"from_mm", l.from * 1e3}, {"to_mm", l.to * 1e3}, {"porosity", l.porosity}});
    j[key] = rows;
  }
  return j;
}

}  // namespace drpack
