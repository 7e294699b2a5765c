#pragma once
// The schema rows of wide-window recovery (branch_bound_matcher.h), declared once for
// every engine that offers it (the "correlation" and "rbpf" objects hold them at their own
// level): any options struct with members wideMatch, wideMatchBelow, wideMinScore,
// wideRevisitDistance, wideRevisitFraction, wideRevisitRange and `WideMatchOptions wide`.
#include "common/option_schema.h"

namespace pfslam {

template <class T>
void addWideMatchRows(OptionTable<T>& t) {
  t.add("wideMatch", &T::wideMatch, "", unbounded(),
        "Branch-and-bound search over a wide window when the local match explains too little");
  t.add("wideMatchBelow", &T::wideMatchBelow, "", closedRange(0, 1),
        "Search wide when fewer than this fraction of endpoints lie on or next to the map");
  t.add("wideMinScore", &T::wideMinScore, "", closedRange(0, 1),
        "Accept the wide match only when its mean endpoint score reaches this");
  t.add("wideRevisitDistance", &T::wideRevisitDistance, "m", nonNegative(),
        "Also search wide at a revisit: scan on map seen this much travel ago (0 = off)");
  t.add("wideRevisitFraction", &T::wideRevisitFraction, "", closedRange(0, 1),
        "… when at least this fraction of the near endpoints fall on such old map");
  t.add("wideRevisitRange", &T::wideRevisitRange, "m", positive(),
        "Near endpoints: map within this range of the robot is stamped as visited");
  t.add(
      "wideLinearWindow", [](auto& o) -> auto& { return o.wide.linearWindow; }, "m",
      openClosed(0, 5), "Half-width of the wide search's translation window");
  t.add(
      "wideAngularWindow", [](auto& o) -> auto& { return o.wide.angularWindow; }, "rad",
      openClosed(0, 3.1416), "Half-width of the wide search's yaw window");
  t.add(
      "wideAngularStep", [](auto& o) -> auto& { return o.wide.angularStep; }, "rad", nonNegative(),
      "Yaw step of the wide search (0 = from the resolution, Hess 2016)");
}

// The loop-closing rows (branch_bound_matcher.h: oldMapMatch), for an options struct with
// members wideOldMap, wideOldMapMargin and wideOldMapWindow.
template <class T>
void addOldMapRows(OptionTable<T>& t) {
  t.add("wideOldMap", &T::wideOldMap, "", unbounded(),
        "At a revisit, score the wide search against the old map only (stamped before "
        "wideRevisitDistance)");
  t.add("wideOldMapMargin", &T::wideOldMapMargin, "", closedRange(0, 1),
        "Take the old-map pose when its mean old-map score beats by this the local match's and "
        "any pose 0.5 m or more away");
  t.add("wideOldMapWindow", &T::wideOldMapWindow, "m", openClosed(0, 5),
        "Half-width of the loop-closing search's translation window (drift since the place)");
}

}  // namespace pfslam
