// SPDX-License-Identifier: Apache-2.0
// `rangefinder report --dataset DIR --plot FILE.png`: a dataset's accuracy as a gnuplot figure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/gnuplot.h"
#include "app/cli/measure_dataset.h"
#include "app/cli/output.h"
#include "app/ranging/area_cubic_model.h"

namespace rangefinder::cli {
namespace {

struct ReportOptions {
    std::string dataset, plot, title, config;
    std::string gnuplot = "gnuplot";
    int width = 900, height = 1000;
};

// The generated script: the measurements as inline data blocks, then the two panels.
std::string plotScript(const ReportOptions& opt, const std::string& png, const std::string& title,
                       std::span<const Row> rows, std::span<const TableRow> table,
                       const ranging::AreaCubicModel& model) {
    std::ostringstream s;
    s.precision(10);
    double lo = model.span().minCm, hi = model.span().maxCm;
    for (const Row& r : rows)
        if (r.actualCm) {
            lo = std::min(lo, *r.actualCm);
            hi = std::max(hi, *r.actualCm);
        }
    lo = std::floor(lo - 2);
    hi = std::ceil(hi + 2);

    s << gnuplot::pngTerminal(png, opt.width, opt.height);
    // Each pair: actual, left area, right area, mean area, distance, error %.
    s << "$pairs << EOD\n";
    for (const Row& r : rows)
        if (r.actualCm && r.pair.distanceCm)
            s << *r.actualCm << " " << r.pair.left.blob->area << " " << r.pair.right.blob->area
              << " " << r.pair.areaMean << " " << *r.pair.distanceCm << " "
              << ranging::errorPercent(*r.pair.distanceCm, *r.actualCm) << "\n";
    s << "EOD\n";
    // Each distance: actual, mean areas (left right pair), distance of the mean pair, error %,
    // 3 s/sqrt(n) of the distance in % of the actual distance.
    s << "$groups << EOD\n";
    for (const TableRow& t : table)
        if (t.actualCm && t.distanceCm)
            s << *t.actualCm << " " << t.leftArea << " " << t.rightArea << " " << t.meanArea << " "
              << *t.distanceCm << " " << *t.errorPct << " "
              << 300 * t.standardErrorCm.value_or(0) / *t.actualCm << "\n";
    s << "EOD\n";
    const auto& c = model.cubic().c;
    s << "model(x) = " << c[3] << "*x**3 + " << c[2] << "*x**2 + " << c[1] << "*x + " << c[0]
      << "\n";
    s << "set multiplot layout 2,1 title " << gnuplot::quoted(title) << "\n"
      << "set grid\n"
      << "set lmargin 12\nset rmargin 4\n"
      << "set xrange [" << lo << ":" << hi << "]\n"
      << "set xlabel 'Actual distance (cm)'\n"
      << "set object 1 rect from " << model.span().minCm << ", graph 0 to " << model.span().maxCm
      << ", graph 1 behind fc rgb '#f2f2f2' fs solid 1.0 noborder\n"
      << "set key top right box opaque\n"
      << "set title 'Blob area against distance (thesis Fig. 3.16); shaded: calibrated range'\n"
      << "set ylabel 'Area after erosion (px)'\n"
      << "set samples 400\n"
      << "plot model(x) with lines lw 2 lc rgb '#c0392b' title 'model: " << model.name()
      << "', \\\n"
      << "     $pairs using ($1-0.25):2 with points pt 7 ps 0.5 lc rgb '#2e86c1' title 'left "
         "camera', \\\n"
      << "     $pairs using ($1+0.25):3 with points pt 7 ps 0.5 lc rgb '#e67e22' title 'right "
         "camera', \\\n"
      << "     $groups using 1:4 with points pt 4 ps 1.5 lw 2 lc rgb 'black' title 'mean pair "
         "(virtual centre camera)'\n"
      << "set title 'Distance error (paper Fig. 6)'\n"
      << "set ylabel 'Error (%)'\n"
      << "set key top left box opaque\n"
      << "plot 0 with lines lc rgb '#7f8c8d' notitle, \\\n"
      << "     $pairs using 1:6 with points pt 7 ps 0.5 lc rgb '#95a5a6' title 'each pair', \\\n"
      << "     $groups using 1:6:7 with yerrorlines pt 7 ps 1.2 lw 2 lc rgb '#c0392b' title "
         "'mean pair, bars 3 s/sqrt(n)'\n"
      << "unset multiplot\n"
      << "set output\n";
    return s.str();
}

int report(const ReportOptions& opt, Streams io) {
    // Fail on an unwritable output first, with the reason, not later in gnuplot's words.
    if (auto why = gnuplot::targetError(opt.plot)) {
        io.err << "rangefinder report: " << *why << "\n";
        return kBadInput;
    }
    auto settings = loadConfigOption(opt.config);
    if (!settings) {
        io.err << "rangefinder report: " << settings.error() << "\n";
        return kBadConfig;
    }
    const ranging::AreaCubicModel model(
        ranging::Cubic{settings->ranging.cubic}, settings->ranging.span, "thesis_cubic",
        ranging::AreaSource::Centre, ranging::kThesisRelativeUncertainty,
        ranging::ConsistencyRule{settings->ranging.consistencySigma});
    auto measured = measureDataset(opt.dataset, model, settings->vision);
    if (!measured) {
        io.err << "rangefinder report: " << measured.error() << "\n";
        return kBadInput;
    }
    const std::vector<TableRow> table = tableRows(measured->rows, model);
    const TableError error = tableError(table);
    if (error.rows == 0) {
        io.err << "rangefinder report: " << measured->dataset.manifest.string()
               << ": no pair with both an actual_cm and a measured distance: nothing to plot\n";
        return kBadInput;
    }
    std::string title = opt.title;
    if (title.empty()) {
        const std::filesystem::path dir = std::filesystem::absolute(opt.dataset).lexically_normal();
        title = (dir.has_filename() ? dir.filename() : dir.parent_path().filename()).string();
        char worst[160];
        std::snprintf(worst, sizeof worst,
                      ": max |error| %.2f %%, mean |error| %.2f %% over %zu distances",
                      error.maxPct, error.meanPct, error.rows);
        title += worst;
    }
    const auto script = [&](const std::string& png) {
        return plotScript(opt, png, title, measured->rows, table, model);
    };
    if (auto failure = gnuplot::draw(opt.gnuplot, script, opt.plot)) {
        io.err << "rangefinder report: " << *failure << "\n";
        return kBadInput;
    }
    io.out << "wrote " << opt.plot << ": " << measured->rows.size() << " pairs at " << error.rows
           << " distances, max |error| " << rounded(error.maxPct, 2) << " %, mean |error| "
           << rounded(error.meanPct, 2) << " %\n";
    return kMeasured;
}

} // namespace

void addReportCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<ReportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "report", "Plot a dataset's accuracy: area and error against the actual distance");
    cmd->add_option("--dataset", opt->dataset,
                    "Dataset folder with manifest.csv (left,right,actual_cm)")
        ->required();
    cmd->add_option("--plot", opt->plot, "PNG file to write (two panels)")->required();
    cmd->add_option("--title", opt->title, "Figure title (default: folder name and errors)");
    cmd->add_option("--size", opt->width, "Width in pixels (height is 10/9 of it)")
        ->check(CLI::Range(300, 4000));
    cmd->add_option("--gnuplot", opt->gnuplot, "The gnuplot program to run")->capture_default_str();
    cmd->add_option("--config", opt->config,
                    "Settings file (TOML): the same thresholds and model as the device");
    cmd->footer("Exit codes: 0 written, 2 usage, bad input, or gnuplot missing or failing, 78 "
                "bad settings.");
    cmd->callback([opt, &action] {
        opt->height = opt->width * 10 / 9;
        action = [opt](Streams io) { return report(*opt, io); };
    });
}

} // namespace rangefinder::cli
