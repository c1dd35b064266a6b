#pragma once
// gnuplot scripts for the analysis figures (PNG, pngcairo). Each function
// returns a self-contained script that reads the named CSV from the current
// folder (railvib::io::run_gnuplot runs it there) and writes the named PNG:
// titles, axis labels with units and legends included, so that a user can
// restyle and rerun it.
#include <string>
#include <vector>

#include <railvib/analysis/attenuation.hpp>

namespace railvib::analysis::plots {

/// spectrum.csv (frequency_hz, amplitude): single-sided amplitude vs frequency, 0..f_max_hz.
[[nodiscard]] std::string spectrum_script(const std::string& csv, const std::string& png, const std::string& title,
                                          const std::string& unit, double f_max_hz);

/// third_octave.csv (centre_hz, rms, level_db, …, nominal_hz): band levels as bars.
[[nodiscard]] std::string third_octave_script(const std::string& csv, const std::string& png, const std::string& title,
                                              const std::string& level_label);

/// kb.csv (time_s, kb_f): KB_F(t) with its maximum marked.
[[nodiscard]] std::string kb_script(const std::string& csv, const std::string& png, const std::string& title,
                                    double kb_fmax, double kb_fmax_time_s);

/// One metric against distance on log–log axes with its fits.
struct AttenuationSeries {
  std::string label;   ///< e.g. "PPV [mm/s]"
  int column = 2;      ///< 1-based column of the CSV holding the metric
  PowerLawFit power_law;
  bool has_bornitz = false;
  BornitzFit bornitz;
};
/// The axes span the data (d_min..d_max, y_min..y_max) with a margin.
[[nodiscard]] std::string attenuation_script(const std::string& csv, const std::string& png, const std::string& title,
                                             const std::vector<AttenuationSeries>& series, double d_min, double d_max,
                                             double y_min, double y_max);

/// comparison.csv (time_s, one column per series, then rel_<name> columns):
/// series against time (top) and relative differences in % (bottom).
[[nodiscard]] std::string comparison_script(const std::string& csv, const std::string& png, const std::string& title,
                                            const std::vector<std::string>& names, std::size_t base,
                                            const std::string& unit);

/// comparison_spectra.csv (frequency_hz, one amplitude column per series).
[[nodiscard]] std::string comparison_spectra_script(const std::string& csv, const std::string& png,
                                                    const std::string& title, const std::vector<std::string>& names,
                                                    const std::string& unit, double f_max_hz);

}  // namespace railvib::analysis::plots
