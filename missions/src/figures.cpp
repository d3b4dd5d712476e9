#include "impact/missions/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "impact/scaling/wave_speed.hpp"
#include "impact/support/csv.hpp"
#include "impact/support/error.hpp"

namespace impact::missions {

namespace fs = std::filesystem;

std::vector<FigureFormat> parse_figure_formats(const std::string& name) {
  if (name == "svg") return {FigureFormat::kSvg};
  if (name == "png") return {FigureFormat::kPng};
  if (name == "both") return {FigureFormat::kSvg, FigureFormat::kPng};
  throw InputError("unknown figure format '" + name + "' (expected svg, png or both)");
}

std::string find_gnuplot() {
  if (const char* program = std::getenv("IMPACT_GNUPLOT"); program != nullptr && *program) {
    if (fs::is_regular_file(program)) return program;
    throw InputError(std::string("IMPACT_GNUPLOT=") + program +
                     ": no such program (unset it to use gnuplot from PATH)");
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "gnuplot";
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.string();
  }
  throw InputError(
      "gnuplot not found on PATH: figures need it; install the Debian package gnuplot-nox "
      "(apt-get install gnuplot-nox) or set IMPACT_GNUPLOT");
}

namespace {

// A string in gnuplot's single quotes ('' stands for ').
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A path in the shell's single quotes.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string datablock(const std::string& name, const std::vector<double>& x,
                      const std::vector<double>& y) {
  std::string block = "$" + name + " << EOD\n";
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    block += fmt::format("{:.10g} {:.10g}\n", x[i], y[i]);
  }
  return block + "EOD\n";
}

const char* extension(FigureFormat format) {
  return format == FigureFormat::kSvg ? "svg" : "png";
}

std::string terminal(FigureFormat format) {
  return format == FigureFormat::kSvg
             ? "set terminal svg size 960,680 dynamic enhanced font 'Helvetica,14' background "
               "rgb 'white'\n"
             : "set terminal pngcairo size 1280,900 enhanced font 'Helvetica,16' background rgb "
               "'white'\n";
}

// Runs `body` (data and plot commands) once per format; returns the files.
std::vector<std::string> render(const std::string& body, const std::string& output_base,
                                const std::vector<FigureFormat>& formats) {
  const std::string gnuplot = find_gnuplot();
  const fs::path base(output_base);
  if (base.has_parent_path()) {
    std::error_code error;
    fs::create_directories(base.parent_path(), error);
    if (error) {
      throw InputError(base.parent_path().string() + ": cannot create folder: " + error.message());
    }
  }
  std::vector<std::string> files;
  for (FigureFormat format : formats) {
    const std::string output = output_base + "." + extension(format);
    const std::string script = output + ".gp";
    const std::string log = output + ".log";
    {
      std::ofstream out(script);
      if (!out) throw InputError(script + ": cannot open for writing");
      out << terminal(format) << "set output " << quoted(output) << "\n"
          << body << "unset output\n";
      if (!out) throw InputError(script + ": write failed");
    }
    std::error_code ignored;
    fs::remove(output, ignored);
    const std::string command =
        shell_quoted(gnuplot) + " " + shell_quoted(script) + " >" + shell_quoted(log) + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log_in(log);
    const std::string messages((std::istreambuf_iterator<char>(log_in)), {});
    fs::remove(log, ignored);
    if (status != 0 || !fs::is_regular_file(output) || fs::file_size(output) == 0) {
      std::string first_line = messages.substr(0, messages.find_first_of("\n", 1));
      throw NumericalError("gnuplot failed on " + script + " (kept for inspection): " +
                           (first_line.empty() ? "no output file" : first_line));
    }
    fs::remove(script, ignored);
    files.push_back(output);
  }
  return files;
}

std::string plot_list(const std::vector<std::string>& items) {
  std::string list = "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) list += (i == 0 ? "" : ", \\\n     ") + items[i];
  return list + "\n";
}

}  // namespace

std::vector<std::string> plot_escape_curves(const std::vector<CaseCurve>& curves,
                                            double grain_radius_m, const std::string& output_base,
                                            const std::vector<FigureFormat>& formats) {
  if (curves.empty()) throw InputError("no case to plot");
  std::string body;
  std::vector<std::string> items;
  double x_min = 1e300, x_max = 0.0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const EscapeCurve& curve = curves[i].curve;
    body += datablock(fmt::format("case{}", i), curve.distance_m, curve.grain_radius_m);
    items.push_back(fmt::format("$case{} using 1:2 with lines lw 2 title {} noenhanced", i,
                                quoted(curves[i].evaluation.impact_case.id)));
    x_min = std::min(x_min, curve.distance_m.front());
    x_max = std::max(x_max, curve.distance_m.back());
  }
  items.push_back("x with lines dt 3 lw 2 lc rgb 'gray40' title 'r_p = R (limit)'");
  items.push_back(fmt::format("{:.10g} with lines dt 2 lw 2 lc rgb 'purple' title 'r_p = {:g} mm'",
                              grain_radius_m, grain_radius_m * 1000.0));
  body += fmt::format(
      "set logscale xy\n"
      "set xrange [{:g}:{:g}]\n"
      "set yrange [1e-7:10]\n"
      "set samples 400\n"
      "set format x '10^{{%L}}'\n"
      "set format y '10^{{%L}}'\n"
      "set grid xtics ytics mxtics mytics lc rgb 'gray85'\n"
      "set xlabel 'distance R from the contact''s edge (m)'\n"
      "set ylabel 'largest grain radius r_p reaching escape speed (m)'\n"
      "set title 'Grains reaching escape speed (Sanchez, Scheeres and Quillen 2022, v_p = "
      "v_{{esc}})'\n"
      "set key inside left bottom box opaque\n",
      x_min, x_max);
  body += plot_list(items);
  return render(body, output_base, formats);
}

namespace {

// Reads the rows of `path` whose named columns are all non-empty; `columns`
// lists, for each wanted value, the header names accepted for it (the first
// found wins). Every kept value must be a finite number.
std::vector<std::vector<double>> read_csv_columns(
    const std::string& path, const std::vector<std::vector<std::string>>& columns,
    const std::string& description) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": no such file");
  std::string line;
  std::vector<int> index(columns.size(), -1);
  bool have_header = false;
  std::vector<std::vector<double>> values(columns.size());
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (!have_header) {
      have_header = true;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        for (const std::string& name : columns[c]) {
          const auto found = std::find(cells.begin(), cells.end(), name);
          if (found != cells.end()) {
            index[c] = static_cast<int>(found - cells.begin());
            break;
          }
        }
        if (index[c] < 0) throw InputError(path + ": the header must name " + description);
      }
      continue;
    }
    if (static_cast<int>(cells.size()) <= *std::max_element(index.begin(), index.end())) {
      throw InputError(fmt::format("{}:{}: too few columns", path, line_number));
    }
    bool complete = true;
    for (const int c : index) complete = complete && !cells[static_cast<std::size_t>(c)].empty();
    if (!complete) continue;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& text = cells[static_cast<std::size_t>(index[c])];
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || !std::isfinite(value)) {
        throw InputError(
            fmt::format("{}:{}: expected a number, got '{}'", path, line_number, text));
      }
      values[c].push_back(value);
    }
  }
  if (values.front().empty()) throw InputError(path + ": no row with " + description);
  return values;
}

// Adds (x, y) to `points` if both are positive, else counts it left out.
void add_point(MeasuredPoints& points, double x, double y) {
  if (x > 0.0 && y > 0.0) {
    points.x.push_back(x);
    points.y.push_back(y);
  } else {
    ++points.left_out;
  }
}

// The gnuplot item drawing the datablock $measured of `points`, its legend
// counting the points left out.
std::string measured_item(const MeasuredPoints& points) {
  const std::string label =
      points.left_out == 0
          ? std::string("measured")
          : fmt::format("measured ({} with a value <= 0 not drawn)", points.left_out);
  return "$measured using 1:2 with points pt 7 ps 1.2 lc rgb 'black' title " + quoted(label) +
         " noenhanced";
}

}  // namespace

MeasuredPoints read_wave_speed_csv(const std::string& path) {
  // A DEM summary (dem/experiments) names the stable pressure P_s = P_c + P_i,
  // the pressure of the v_w law; any other table may call it pressure_pa.
  // Rows without both values (a DEM summary's pulse runs) are skipped.
  const auto values =
      read_csv_columns(path, {{"stable_pressure_pa", "pressure_pa"}, {"wave_speed_m_s"}},
                       "the columns pressure_pa and wave_speed_m_s");
  MeasuredPoints points;
  for (std::size_t k = 0; k < values[0].size(); ++k) add_point(points, values[0][k], values[1][k]);
  if (points.x.empty()) throw InputError(path + ": no row with positive pressure and wave speed");
  return points;
}

MeasuredPoints read_csv_points(const std::string& path, const std::string& x_column,
                               const std::string& y_column, const std::string& filter_column,
                               double filter_value) {
  std::vector<std::vector<std::string>> columns{{x_column}, {y_column}};
  if (!filter_column.empty()) columns.push_back({filter_column});
  const std::string description = "the columns " + x_column + " and " + y_column +
                                  (filter_column.empty() ? "" : " and " + filter_column);
  const auto values = read_csv_columns(path, columns, description);
  MeasuredPoints points;
  for (std::size_t k = 0; k < values[0].size(); ++k) {
    if (!filter_column.empty() && std::abs(values[2][k] / filter_value - 1.0) > 1e-6) continue;
    add_point(points, values[0][k], values[1][k]);
  }
  if (points.x.empty() && filter_column.empty()) {
    throw InputError(fmt::format("{}: no row with positive {} and {}", path, x_column, y_column));
  }
  return points;
}

std::vector<std::string> plot_power_law(const PowerLawFigure& figure,
                                        const std::string& output_base,
                                        const std::vector<FigureFormat>& formats) {
  if (figure.measured.x.empty()) {
    throw InputError("no measured points to draw in the figure '" + figure.title + "'");
  }
  const auto [x_low, x_high] =
      std::minmax_element(figure.measured.x.begin(), figure.measured.x.end());
  // Half a decade beyond the points on each side.
  const double x_min = *x_low / std::sqrt(10.0), x_max = *x_high * std::sqrt(10.0);
  std::string body = datablock("measured", figure.measured.x, figure.measured.y);
  std::vector<std::string> items;
  const auto law_item = [&](const scaling::PowerLaw& law, const std::string& label,
                            const char* style) {
    return fmt::format(
        "{:.10g} * x**{:.10g} with lines {} title {} noenhanced", law.coefficient, law.exponent,
        style, quoted(fmt::format("{}: {:.4g} x^{:.3g}", label, law.coefficient, law.exponent)));
  };
  items.push_back(law_item(figure.fitted, figure.fitted_label, "lw 2 lc rgb 'dark-red'"));
  items.push_back(law_item(figure.reference, figure.reference_label, "lw 2 dt 2 lc rgb 'navy'"));
  items.push_back(measured_item(figure.measured));
  body += fmt::format(
      "set logscale xy\n"
      "set xrange [{:g}:{:g}]\n"
      "set samples 200\n"
      "set grid xtics ytics mxtics mytics lc rgb 'gray85'\n"
      "set xlabel {} noenhanced\n"
      "set ylabel {} noenhanced\n"
      "set title {} noenhanced\n"
      "set key left top box opaque\n",
      x_min, x_max, quoted(figure.x_label), quoted(figure.y_label),
      quoted(figure.title + " (" + figure.law_text + ")"));
  body += plot_list(items);
  return render(body, output_base, formats);
}

std::vector<std::string> plot_wave_speed(const scaling::Calibration& calibration,
                                         const MeasuredPoints* measured,
                                         const std::string& output_base,
                                         const std::vector<FigureFormat>& formats) {
  const std::vector<scaling::WaveSpeedLaw> laws = scaling::wave_speed_laws(calibration);
  if (laws.empty() && measured == nullptr) {
    throw InputError(calibration.file_path + ": the calibration has no [[wave_speed]] fit to plot");
  }
  if (measured != nullptr && measured->x.empty()) {
    throw InputError("no measured points to draw in the wave-speed figure");
  }
  double p_min = 0.1, p_max = 5e4;  // the paper's confining pressures
  if (measured != nullptr) {
    const auto [low, high] = std::minmax_element(measured->x.begin(), measured->x.end());
    p_min = std::min(p_min, *low);
    p_max = std::max(p_max, *high);
  }
  std::string body;
  std::vector<std::string> items;
  constexpr int kPoints = 200;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    std::vector<double> pressure, speed;
    for (int k = 0; k < kPoints; ++k) {
      const double p = p_min * std::pow(p_max / p_min, static_cast<double>(k) / (kPoints - 1));
      pressure.push_back(p);
      speed.push_back(scaling::wave_speed(laws[i], p));
    }
    body += datablock(fmt::format("fit{}", i), pressure, speed);
    items.push_back(
        fmt::format("$fit{} using 1:2 with lines lw 2 title {} noenhanced", i,
                    quoted(fmt::format("{}: v_w = sqrt({:.6g} + {:.6g} P^{:.4g})", laws[i].label,
                                       laws[i].a_m2_s2, laws[i].b, laws[i].c))));
  }
  if (measured != nullptr) {
    body += datablock("measured", measured->x, measured->y);
    items.push_back(measured_item(*measured));
  }
  body += fmt::format(
      "set logscale xy\n"
      "set xrange [{:g}:{:g}]\n"
      "set format x '10^{{%L}}'\n"
      "set grid xtics ytics mxtics mytics lc rgb 'gray85'\n"
      "set xlabel 'stable pressure P (Pa)'\n"
      "set ylabel 'wave speed v_w (m/s)'\n"
      "set title {} noenhanced\n"
      "set key left top box opaque\n",
      p_min, p_max, quoted("Compression-front speed, calibration " + calibration.id));
  body += plot_list(items);
  return render(body, output_base, formats);
}

std::vector<std::string> plot_uncertainty(const std::vector<UncertaintyResult>& results,
                                          const std::string& output_base,
                                          const std::vector<FigureFormat>& formats) {
  if (results.empty()) throw InputError("no case to plot");
  std::string body;
  std::vector<std::string> items;
  constexpr std::size_t kMaxPoints = 400;
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::vector<double> radii = results[i].lofting_radius_m;
    std::sort(radii.begin(), radii.end());
    const std::size_t n = radii.size();
    const std::size_t first =
        static_cast<std::size_t>(std::upper_bound(radii.begin(), radii.end(), 0.0) - radii.begin());
    std::vector<double> x, y;
    const std::size_t stride = std::max<std::size_t>(1, (n - first) / kMaxPoints);
    for (std::size_t k = first; k < n; k += stride) {
      x.push_back(radii[k]);
      y.push_back(static_cast<double>(k + 1) / static_cast<double>(n));
    }
    if (first < n && x.back() != radii.back()) {
      x.push_back(radii.back());
      y.push_back(1.0);
    }
    if (x.empty()) continue;  // never lofted: nothing on a log axis
    body += datablock(fmt::format("cdf{}", i), x, y);
    items.push_back(fmt::format("$cdf{} using 1:2 with steps lw 2 title {} noenhanced", i,
                                quoted(fmt::format("{} ({:.0f}% not lofted)", results[i].case_id,
                                                   100.0 * results[i].fraction_not_lofted))));
  }
  if (items.empty()) throw InputError("no sample of any case is lofted: nothing to plot");
  body += fmt::format(
      "set logscale x\n"
      "set yrange [0:1]\n"
      "set format x '10^{{%L}}'\n"
      "set grid xtics ytics mxtics lc rgb 'gray85'\n"
      "set xlabel 'lofting radius R of grains of radius {:g} m (m from the contact''s edge)'\n"
      "set ylabel 'fraction of samples with lofting radius <= R'\n"
      "set title 'Monte Carlo lofting-radius distributions ({} samples, seed {})'\n"
      "set key outside below box\n"
      "set bmargin 10\n",
      results.front().grain_radius_m, results.front().samples, results.front().seed);
  body += plot_list(items);
  return render(body, output_base, formats);
}

}  // namespace impact::missions
