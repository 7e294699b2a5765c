// ParametersPanel: the "rbpf" engine's group (slam/rbpf_options.h: Grisetti, Stachniss,
// Burgard, IEEE T-RO 2007; GMapping's parameter names in the tooltips' brackets).
#include <QFormLayout>
#include <QGroupBox>

#include "panels/form_fields.h"
#include "panels/parameters_panel.h"

namespace pfslam {

namespace {
constexpr double kRadToDeg = 57.29577951308232;
}

QWidget* ParametersPanel::buildRbpfGroup() {
  auto* box = new QGroupBox(tr("RBPF (per-particle maps)"));
  box->setToolTip(
      tr("Options of the \"rbpf\" engine only: a Rao-Blackwellized particle "
         "filter with a map per particle and a scan-matched proposal"));
  auto* form = new QFormLayout(box);
  addInt(
      form, "rbpf.particles", tr("Particles"),
      {1, 10000, 5, tr(" particles"),
       tr("Particles of the rbpf engine, each with its own (copy-on-write) map [particles]")},
      [](const SlamOptions& o) { return static_cast<long long>(o.rbpf.particles); },
      [](SlamOptions& o, long long v) { o.rbpf.particles = static_cast<std::size_t>(v); });
  addDouble(form, "rbpf.linearUpdate", tr("Update after"),
            {0.0, 10.0, 0.05, 2, tr(" m"),
             tr("The filter updates once the odometry has travelled this far since the last "
                "update [linearUpdate]")},
            [](SlamOptions& o) -> double& { return o.rbpf.linearUpdate; });
  addDouble(
      form, "rbpf.angularUpdate", tr("… or turned"),
      {0.0, 180.0, 1.0, 1, tr(" °"),
       tr("… or turned this much (shown in degrees, stored in radians) [angularUpdate]")},
      [](SlamOptions& o) -> double& { return o.rbpf.angularUpdate; }, true, kRadToDeg);
  addDouble(form, "rbpf.resampleThreshold", tr("Resample below N_eff"),
            {0.0, 1.0, 0.05, 2, tr(" × N"),
             tr("Selective resampling: only when N_eff = 1/Σw² falls below this fraction of "
                "N [resampleThreshold]")},
            [](SlamOptions& o) -> double& { return o.rbpf.resampleThreshold; });
  addChoice(
      form, "rbpf.refineIntermediate", tr("Scans between updates"),
      {tr("Odometry"), tr("Refined on the map")},
      tr("Poses of the scans between filter updates: the odometry from the last update, or "
         "that pose refined by Gauss–Newton against the best particle's map"),
      [](const SlamOptions& o) { return o.rbpf.refineIntermediate ? 1 : 0; },
      [](SlamOptions& o, int i) { o.rbpf.refineIntermediate = i == 1; });
  addDouble(
      form, "rbpf.resolution", tr("Map resolution"),
      {0.005, 1.0, 0.01, 3, tr(" m/cell"), tr("Side of one cell of the particles' maps [delta]")},
      [](SlamOptions& o) -> double& { return o.rbpf.resolution; });
  addDouble(form, "rbpf.maxUrange", tr("Usable range"),
            {0.1, 200.0, 1.0, 1, tr(" m"),
             tr("Beams up to this range mark their end cell occupied; longer ones only clear "
                "free space [maxUrange]")},
            [](SlamOptions& o) -> double& { return o.rbpf.maxUrange; });
  addDouble(form, "rbpf.sigma", tr("Endpoint σ"),
            {0.001, 1.0, 0.01, 3, tr(" m"),
             tr("Standard deviation of a beam endpoint in the likelihood field [sigma]")},
            [](SlamOptions& o) -> double& { return o.rbpf.sigma; });
  addDouble(form, "rbpf.maxDistance", tr("Field truncation"),
            {0.01, 5.0, 0.05, 2, tr(" m"),
             tr("Distance to the nearest occupied cell beyond which an endpoint counts as "
                "unmatched (distance transform truncation)")},
            [](SlamOptions& o) -> double& { return o.rbpf.maxDistance; });
  addDouble(form, "rbpf.matchPriorGain", tr("Odometry prior in matching"),
            {0.0, 100.0, 0.5, 2, tr(" ×"),
             tr("Weight of the odometry prior in the scan matcher: 0 = none, 1 = the odometry "
                "noise model against independent endpoints")},
            [](SlamOptions& o) -> double& { return o.rbpf.matchPriorGain; });
  addDouble(form, "rbpf.srr", tr("Odometry σ trans ← trans"),
            {0.0, 10.0, 0.01, 3, tr(" m/m"), tr("Translation noise per metre travelled [srr]")},
            [](SlamOptions& o) -> double& { return o.rbpf.srr; });
  addDouble(form, "rbpf.stt", tr("Odometry σ rot ← rot"),
            {0.0, 10.0, 0.01, 3, tr(" rad/rad"), tr("Rotation noise per radian turned [stt]")},
            [](SlamOptions& o) -> double& { return o.rbpf.stt; });
  addDouble(form, "rbpf.weightGain", tr("Weight gain"),
            {0.0001, 1.0, 0.005, 4, tr(" ×"),
             tr("Log weights grow by this factor times log η (the proposal's normaliser): "
                "smaller keeps more particles alive [1/(ogain·N)]")},
            [](SlamOptions& o) -> double& { return o.rbpf.weightGain; });
  return box;
}

}  // namespace pfslam
