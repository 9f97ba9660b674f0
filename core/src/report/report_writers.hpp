// The files of a report, one writer each (summary_files.cpp, gnuplot_plots.cpp,
// markdown_page.cpp); report.cpp calls them in turn. Each returns the names
// of the files it wrote, relative to the report folder.
#pragma once

#include <aidrl/core/report.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace aidrl::report_detail {

/// The report as one JSON object (summary.json, and `aidrl report --json`).
nlohmann::json summary_json(const ReportData &data);

/// summary.csv (per method and evaluation step), summary_methods.csv (per
/// method and baseline) and tracking_segments.csv (per controller and
/// set-point step of the tracking run).
std::vector<std::string> write_summary_csvs(const ReportData &data, const std::string &out_dir);

/// The gnuplot script, its data files (plot_data/) and, if gnuplot is not
/// "", the rendered plots. Throws Error with gnuplot's messages if it fails.
std::vector<std::string> write_plots(const ReportData &data, const std::string &out_dir,
                                     const std::string &gnuplot);

/// The names (without extension) of the plots write_plots makes for data.
std::vector<std::string> plot_names(const ReportData &data);

/// report.md, embedding the PNG plots named in plots (without extension).
std::string write_markdown(const ReportData &data, const std::string &out_dir,
                           const std::vector<std::string> &plots);

/// A file name for a method or baseline id.
std::string data_file_stem(const std::string &kind, const std::string &id);

}  // namespace aidrl::report_detail
