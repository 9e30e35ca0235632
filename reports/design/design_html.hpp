#pragma once
// design.html of `dctsync design`, and the same sections in `dctsync report`'s index.html.

#include <optional>
#include <string>

#include "reports/html/html_page.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// A tuned transport PID (from a tune.json beside design.json) to mark in the region plots.
struct TunedPoint {
  double K = 0.0;
  double Ki_per_s = 0.0;
  std::optional<double> Kd_s;  ///< when the tuner moved K_d too
};

/// Returns the tuned before-sync PID of a tune.json document (docs/formats.md: tuned.parameters),
/// or nullopt when it does not carry K and K_i of that state.
std::optional<TunedPoint> TunedPointOf(const config::Json& tune);

/// Adds the content of design.md plus its plots (Bode of L, |S|, |T|, steps, root loci, the
/// stabilizing regions with the ZN seed, k_max and `tuned` when given), read from a design.json
/// document, to `page` with headings at `level`; throws nlohmann's json exceptions when a field
/// is missing or of the wrong type.
void AddDesignSections(html::HtmlPage& page, const config::Json& design, int level,
                       const std::optional<TunedPoint>& tuned);
/// Adds the sections without a tuned point (the form `dctsync report` takes).
void AddDesignSections(html::HtmlPage& page, const config::Json& design, int level);

/// Returns design.html: a self-contained page of AddDesignSections for a design.json document.
std::string DesignHtml(const config::Json& design, const std::optional<TunedPoint>& tuned = std::nullopt);

}  // namespace dctsync::reports
