// ParametersPanel: the "rbpf" engine's group (slam/rbpf_options.h: Grisetti, Stachniss,
// Burgard, IEEE T-RO 2007; GMapping's parameter names in the tooltips' brackets). rbpf
// nests the shared components, so its particles, update gate, grid and odometry noise
// are the rbpf.filter.*, rbpf.mapping.* and rbpf.motion.* rows of the schema.
#include <QFormLayout>
#include <QGroupBox>

#include "panels/option_fields.h"
#include "panels/parameters_panel.h"

namespace pfslam {

QWidget* ParametersPanel::buildRbpfGroup() {
  auto* box = new QGroupBox(tr("RBPF (per-particle maps)"));
  box->setToolTip(
      tr("Options of the \"rbpf\" engine only: a Rao-Blackwellized particle "
         "filter with a map per particle and a scan-matched proposal"));
  auto* form = new QFormLayout(box);
  addOption(form, "rbpf.filter.particles", tr("Particles"), {5, 0, {}});
  addOption(form, "rbpf.mapping.updateDistance", tr("Update after"), {0.05, 2, {}});
  addOption(form, "rbpf.mapping.updateAngle", tr("… or turned"), {1.0, 1, {}});
  addOption(form, "rbpf.filter.resampleRatio", tr("Resample below N_eff"), {0.05, 2, {}});
  addOption(form, "rbpf.refineIntermediate", tr("Scans between updates"),
            {0, 0, {tr("Odometry"), tr("Refined on the map")}});
  addOption(form, "rbpf.mapping.resolution", tr("Map resolution"), {0.01, 3, {}});
  addOption(form, "rbpf.mapping.occupiedThreshold", tr("Occupied above"), {0.05, 2, {}});
  addOption(form, "rbpf.mapping.freeThreshold", tr("Free below"), {0.05, 2, {}});
  addOption(form, "rbpf.mapping.hitGuardCells", tr("Walls kept before a hit"), {1, 0, {}});
  addOption(form, "rbpf.maxUrange", tr("Usable range"), {1.0, 1, {}});
  addOption(form, "rbpf.sigma", tr("Endpoint σ"), {0.01, 3, {}});
  addOption(form, "rbpf.maxDistance", tr("Field truncation"), {0.05, 2, {}});
  addOption(form, "rbpf.matchPriorGain", tr("Odometry prior in matching"), {0.5, 2, {}});
  addOption(form, "rbpf.adaptivePrior", tr("… grown when odometry is better"), {});
  addOption(form, "rbpf.adaptivePriorMax", tr("… up to"), {0.5, 1, {}});
  addOption(form, "rbpf.motion.alpha3", tr("Odometry σ trans ← trans"), {0.01, 3, {}});
  addOption(form, "rbpf.motion.alpha1", tr("Odometry σ rot ← rot"), {0.01, 3, {}});
  addOption(form, "rbpf.weightGain", tr("Weight gain"), {0.005, 4, {}});
  addOption(form, "rbpf.wideMatch", tr("Wide recovery"), {});
  addOption(form, "rbpf.wideMatchBelow", tr("… when explained below"), {0.05, 2, {}});
  addOption(form, "rbpf.wideMaxSigmas", tr("… if farther than"), {0.5, 1, {}});
  addOption(form, "rbpf.wideFarFraction", tr("… only explaining over"), {0.05, 2, {}});
  addOption(form, "rbpf.wideRevisitDistance", tr("Loop closing after"), {5.0, 1, {}});
  addOption(form, "rbpf.wideOldMap", tr("… on the old map only"), {});
  addOption(form, "rbpf.pathAtMean", tr("Reported path"),
            {0, 0, {tr("Drawn poses"), tr("Proposal means")}});
  return box;
}

}  // namespace pfslam
