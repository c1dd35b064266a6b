// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plots through gnuplot (Debian package gnuplot-nox): railvib writes a
// self-contained .gp script beside the CSV it plots, then runs it. The script
// stays in the output so a user can restyle the figure and rerun it. Every
// figure's script is written here (write_gnuplot_script: the commands, the
// analysis plots through them, the campaign report) and starts with the same
// terminal line (png_terminal).
#include <filesystem>
#include <string>

namespace railvib::io {

/// True when a `gnuplot` executable is on PATH.
[[nodiscard]] bool gnuplot_available();

/// Runs `gnuplot script` with `working_dir` as the current folder (so the
/// script refers to files by bare name). Returns false, with a reason in
/// `why`, when gnuplot is missing or fails.
bool run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& working_dir, std::string& why);

/// Quotes a string for a gnuplot script ('…' with '' doubled).
[[nodiscard]] std::string gnuplot_quote(const std::string& s);

/// "set terminal pngcairo size W,H noenhanced font ',F'\n": a PNG of
/// width × height pixels, labels as written (no enhanced-text markup), font
/// size F pt.
[[nodiscard]] std::string png_terminal(int width_px, int height_px, int font_pt);

/// Writes `script` as dir/NAME.gp and returns its path; InputError naming the
/// file when it cannot be written.
std::filesystem::path write_gnuplot_script(const std::filesystem::path& dir, const std::string& name,
                                           const std::string& script);

/// write_gnuplot_script, then run_gnuplot in `dir`: true when gnuplot made
/// the figure, false with a reason in `why` (the script stays either way).
bool plot_figure(const std::filesystem::path& dir, const std::string& name, const std::string& script, std::string& why);

}  // namespace railvib::io
