#include <railvib/soil/clm_fit_files.hpp>

#include <fstream>
#include <sstream>

#include <railvib/core/error.hpp>
#include <railvib/io/csv.hpp>

namespace railvib::soil {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

void write_clm_fit(const ClmFit& f, const std::filesystem::path& csv_path, const std::filesystem::path& toml_path) {
  io::CsvWriter csv(csv_path, {"parameter", "value"});
  const auto& p = f.parameters;
  csv.row("mass_kg", {p.mass_kg});
  csv.row("k_n_m", {p.k_n_m});
  csv.row("c_ns_m", {p.c_ns_m});
  csv.row("k_coupling_n_m", {p.k_coupling_n_m});
  csv.row("c_coupling_ns_m", {p.c_coupling_ns_m});
  csv.row("max_error_db", {f.max_error_db});
  csv.row("rms_error_db", {f.rms_error_db});
  csv.row("max_phase_error_deg", {f.max_phase_error_deg});
  csv.row("max_cross_error_db", {f.max_cross_error_db});
  csv.row("f_lo_hz", {f.spec.f_lo_hz});
  csv.row("f_hi_hz", {f.spec.f_hi_hz});
  csv.close();
  std::ofstream t(toml_path);
  t << "# CLM parameters fitted by railvib (impedance-fitted) over " << io::format_number(f.spec.f_lo_hz) << "-"
    << io::format_number(f.spec.f_hi_hz) << " Hz; direct flexibility error max " << fmt(f.max_error_db)
    << " dB.\n# " << f.note << "\n[foundation]\nmodel = \"clm\"\n"
    << "mass = " << io::format_number(p.mass_kg) << "\n"
    << "k = " << io::format_number(p.k_n_m) << "\n"
    << "c = " << io::format_number(p.c_ns_m) << "\n"
    << "k_coupling = " << io::format_number(p.k_coupling_n_m) << "\n"
    << "c_coupling = " << io::format_number(p.c_coupling_ns_m) << "\n";
  t.flush();
  if (!t) throw InputError({toml_path.string(), 0, 0}, "", "writing this file failed (disk full?)");
}

}  // namespace railvib::soil
