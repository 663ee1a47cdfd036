// SPDX-License-Identifier: Apache-2.0
// `rangefinder calibrate --dataset DIR --out PROFILE.toml`: the area models fitted to pairs at
// known distances, printed as a table, written to a profile and drawn.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/gnuplot.h"
#include "app/cli/measure_dataset.h"
#include "app/cli/output.h"
#include "app/config/profile.h"
#include "app/ranging/area_cubic_model.h"
#include "app/ranging/area_pinhole_model.h"
#include "app/ranging/disc_pose.h"

namespace rangefinder::cli {
namespace {

struct CalibrateOptions {
    std::string dataset, out, plot, config;
    std::string gnuplot = "gnuplot";
    bool noPlot = false;
};

std::string cubicText(const ranging::Cubic& c) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.6g %+.6g d %+.6g d^2 %+.6g d^3", c.c[0], c.c[1], c.c[2],
                  c.c[3]);
    return buf;
}

std::string residualText(const ranging::FitResiduals& r) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%8.3f %8.3f %8.3f", r.rmsCm, r.rmsPct, r.maxPct);
    return buf;
}

void writeFits(std::ostream& out, const ranging::AreaCalibration& a) {
    char line[256];
    std::snprintf(line, sizeof line, "%-14s %-52s %8s %8s %8s\n", "fit", "area(d), d in cm",
                  "rms(cm)", "rms(%)", "max(%)");
    out << line;
    for (const auto& [name, f] :
         {std::pair{"pinhole_left", &a.pinholeLeft}, std::pair{"pinhole_right", &a.pinholeRight},
          std::pair{"edge_left", a.edgeLeft ? &*a.edgeLeft : nullptr},
          std::pair{"edge_right", a.edgeRight ? &*a.edgeRight : nullptr}}) {
        if (!f)
            continue;
        char model[96];
        std::snprintf(model, sizeof model, "pi (%.2f / d - %.3f)^2", f->fit.focalPxCm,
                      f->fit.edgeLossPx);
        std::snprintf(line, sizeof line, "%-14s %-52s %s\n", name, model,
                      residualText(f->residuals).c_str());
        out << line;
    }
    for (const auto& [name, f] :
         {std::pair{"cubic_centre", &a.cubicCentre}, std::pair{"cubic_left", &a.cubicLeft},
          std::pair{"cubic_right", &a.cubicRight}}) {
        std::snprintf(line, sizeof line, "%-14s %-52s %s\n", name, cubicText(f->cubic).c_str(),
                      residualText(f->residuals).c_str());
        out << line;
    }
    out << "span " << fixed(a.span.minCm, 2) << "-" << fixed(a.span.maxCm, 2) << " cm, " << a.pairs
        << " pairs at " << a.distances << " distances, " << a.imageSize.width << "x"
        << a.imageSize.height << " frames\n";
}

// Two panels: each camera's area against distance with its fits; every fit's residuals.
std::string plotScript(const std::string& output, const ranging::AreaCalibration& a,
                       const std::vector<ranging::AreaSample>& samples) {
    std::ostringstream s;
    s.precision(10);
    s << gnuplot::pngTerminal(output, 900, 1000) << "$pairs << EOD\n";
    const ranging::AreaCubicModel centre(a.cubicCentre.cubic, a.span, "",
                                         ranging::AreaSource::Centre);
    const ranging::AreaCubicModel left(a.cubicLeft.cubic, a.span, "", ranging::AreaSource::Left);
    const ranging::AreaCubicModel right(a.cubicRight.cubic, a.span, "", ranging::AreaSource::Right);
    auto pct = [](std::optional<double> d, double actual) {
        return d ? ranging::errorPercent(*d, actual) : 0.0;
    };
    // d, left, right, then the errors of pinhole_left, pinhole_right, cubic_centre, _left, _right.
    for (const ranging::AreaSample& p : samples) {
        vision::Blob l, r;
        l.area = p.leftArea;
        r.area = p.rightArea;
        s << p.distanceCm << " " << p.leftArea << " " << p.rightArea << " "
          << pct(a.pinholeLeft.fit.distanceFor(p.leftArea), p.distanceCm) << " "
          << pct(a.pinholeRight.fit.distanceFor(p.rightArea), p.distanceCm) << " "
          << pct(centre.distanceCm(l, r), p.distanceCm) << " "
          << pct(left.distanceCm(l, r), p.distanceCm) << " "
          << pct(right.distanceCm(l, r), p.distanceCm) << "\n";
    }
    s << "EOD\n";
    auto cubic = [](const ranging::Cubic& c) {
        std::ostringstream f;
        f.precision(12);
        f << "(" << c.c[3] << "*x**3 + " << c.c[2] << "*x**2 + " << c.c[1] << "*x + " << c.c[0]
          << ")";
        return f.str();
    };
    auto pinhole = [](const ranging::PinholeFit& f) {
        std::ostringstream p;
        p.precision(12);
        p << "(pi*(" << f.focalPxCm << "/x - " << f.edgeLossPx << ")**2)";
        return p.str();
    };
    const double lo = a.span.minCm - 0.1 * (a.span.maxCm - a.span.minCm);
    const double hi = a.span.maxCm + 0.1 * (a.span.maxCm - a.span.minCm);
    s << "set multiplot layout 2,1 title " << gnuplot::quoted("calibration: " + a.dataset) << "\n"
      << "set grid\nset lmargin 12\nset rmargin 4\nset samples 400\n"
      << "set xrange [" << lo << ":" << hi << "]\nset xlabel 'Actual distance (cm)'\n"
      << "set key top right box opaque\n"
      << "set title 'Blob area against distance, each camera, with its fits'\n"
      << "set ylabel 'Area after erosion (px)'\n"
      << "plot $pairs using 1:2 with points pt 7 ps 0.6 lc rgb '#2e86c1' title 'left camera', \\\n"
      << "     $pairs using 1:3 with points pt 7 ps 0.6 lc rgb '#e67e22' title 'right camera', \\\n"
      << "     " << pinhole(a.pinholeLeft.fit)
      << " with lines lw 2 lc rgb '#1b4f72' title 'pinhole_left', \\\n"
      << "     " << pinhole(a.pinholeRight.fit)
      << " with lines lw 2 lc rgb '#a04000' title 'pinhole_right', \\\n"
      << "     " << cubic(a.cubicLeft.cubic)
      << " with lines dt 2 lw 1.5 lc rgb '#1b4f72' title 'cubic_left', \\\n"
      << "     " << cubic(a.cubicRight.cubic)
      << " with lines dt 2 lw 1.5 lc rgb '#a04000' title 'cubic_right', \\\n"
      << "     " << cubic(a.cubicCentre.cubic)
      << " with lines dt 3 lw 1.5 lc rgb '#7f8c8d' title 'cubic_centre (mean area)'\n"
      << "set title 'Distance error of each fit on the calibration pairs'\n"
      << "set ylabel 'Error (%)'\nset key top left box opaque\n"
      << "plot 0 with lines lc rgb '#7f8c8d' notitle, \\\n"
      << "     $pairs using ($1-0.12):4 with points pt 7 ps 0.7 lc rgb '#1b4f72' title "
         "'pinhole_left', \\\n"
      << "     $pairs using ($1-0.04):5 with points pt 7 ps 0.7 lc rgb '#a04000' title "
         "'pinhole_right', \\\n"
      << "     $pairs using ($1+0.04):7 with points pt 6 ps 0.7 lc rgb '#1b4f72' title "
         "'cubic_left', \\\n"
      << "     $pairs using ($1+0.12):8 with points pt 6 ps 0.7 lc rgb '#a04000' title "
         "'cubic_right', \\\n"
      << "     $pairs using 1:6 with points pt 4 ps 0.7 lc rgb '#7f8c8d' title 'cubic_centre'\n"
      << "unset multiplot\nset output\n";
    return s.str();
}

// A pair's edge ellipse area for the edge fit: 0 (no edge fit from this set) without an edge or
// where the sensor clipped the disc's surroundings, which pulls the edge in: a fit of such edges
// would read every unclipped disc near (docs/method.md 1a).
double edgeAreaForFit(const vision::Blob& blob) {
    return ranging::edgeClipped(blob) ? 0 : ranging::edgeArea(blob).value_or(0);
}

int calibrate(const CalibrateOptions& opt, Streams io) {
    auto settings = loadConfigOption(opt.config);
    if (!settings) {
        io.err << "rangefinder calibrate: " << settings.error() << "\n";
        return kBadConfig;
    }
    const ranging::AreaCubicModel thesis; // only the detections are used
    auto measured = measureDataset(opt.dataset, thesis, settings->vision);
    if (!measured) {
        io.err << "rangefinder calibrate: " << measured.error() << "\n";
        return kBadInput;
    }
    std::vector<ranging::AreaSample> samples;
    std::size_t clipped = 0; // pairs whose edge had clipped surroundings
    for (std::size_t i = 0; i < measured->rows.size(); ++i) {
        const Row& r = measured->rows[i];
        const drivers::DatasetRow& row = measured->dataset.rows[i];
        if (!r.actualCm) {
            io.err << "rangefinder calibrate: " << measured->dataset.manifest.string() << ":"
                   << row.line << ": no actual_cm: calibrating needs the distance of every pair\n";
            return kBadInput;
        }
        if (r.pair.left.status != vision::TargetStatus::Ok ||
            r.pair.right.status != vision::TargetStatus::Ok) {
            io.err << "rangefinder calibrate: " << measured->dataset.manifest.string() << ":"
                   << row.line << ": left out (left " << toString(r.pair.left.status) << ", right "
                   << toString(r.pair.right.status) << ")\n";
            continue;
        }
        samples.push_back({*r.actualCm, r.pair.left.blob->area, r.pair.right.blob->area,
                           edgeAreaForFit(*r.pair.left.blob), edgeAreaForFit(*r.pair.right.blob)});
        clipped +=
            ranging::edgeClipped(*r.pair.left.blob) || ranging::edgeClipped(*r.pair.right.blob);
    }
    if (clipped > 0)
        io.err << "rangefinder calibrate: " << measured->dataset.manifest.string() << ": in "
               << clipped << " pairs the sensor clipped the paper around the disc, so the "
               << "profile gets no edge fit ([area.edge_left], [area.edge_right]) and a tilted "
               << "disc or a warm lamp is corrected less well: calibrate in less light\n";
    auto fitted = ranging::calibrateAreas(samples, measured->frameSize);
    if (!fitted) {
        io.err << "rangefinder calibrate: " << measured->dataset.manifest.string() << ": "
               << fitted.error() << "\n";
        return kBadInput;
    }
    fitted->dataset = opt.dataset;
    writeFits(io.out, *fitted);
    auto written = config::updateProfile(opt.out, *fitted);
    if (!written) {
        io.err << "rangefinder calibrate: " << written.error() << "\n";
        return kBadInput;
    }
    io.out << "wrote " << opt.out << " ([area]" << (written->stereo ? "; its [stereo] kept" : "")
           << ")\n";
    if (opt.noPlot)
        return kMeasured;
    const std::string plot = opt.plot.empty()
                                 ? std::filesystem::path(opt.out).replace_extension(".png").string()
                                 : opt.plot;
    const auto script = [&](const std::string& png) { return plotScript(png, *fitted, samples); };
    if (auto failure = gnuplot::draw(opt.gnuplot, script, plot)) {
        io.err << "rangefinder calibrate: the profile is written, the plot is not: " << *failure
               << "\n";
        return kBadInput;
    }
    io.out << "wrote " << plot << "\n";
    return kMeasured;
}

} // namespace

void addCalibrateCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<CalibrateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate", "Fit the area models (pinhole and cubic, per camera) to pairs at known "
                     "distances and write them to a profile");
    cmd->add_option("--dataset", opt->dataset,
                    "Dataset folder with manifest.csv (left,right,actual_cm): the disc at known "
                    "distances, never the frames you will score")
        ->required();
    cmd->add_option("--out", opt->out,
                    "Profile to write (TOML); an existing profile keeps its [stereo] tables")
        ->required();
    auto* plot = cmd->add_option("--plot", opt->plot, "PNG of the fits (default: PROFILE.png)");
    cmd->add_flag("--no-plot", opt->noPlot, "Do not draw the fits")->excludes(plot);
    cmd->add_option("--gnuplot", opt->gnuplot, "The gnuplot program to run")->capture_default_str();
    cmd->add_option("--config", opt->config, "Settings file (TOML): the vision thresholds");
    cmd->footer("Exit codes: 0 written, 2 usage or bad input (a pair without actual_cm, too few "
                "distances, an unwritable profile, gnuplot failing), 78 bad settings.");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return calibrate(*opt, io); }; });
}

} // namespace rangefinder::cli
