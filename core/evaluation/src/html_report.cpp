#include <grasp/evaluation/html_report.hpp>

#include <grasp/util/xml_text.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace grasp::evaluation {

namespace {

std::string number(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string percent(double fraction) { return number(100.0 * fraction, 1) + " %"; }

double rate_of(const RateReport& r) {
    return r.trials ? static_cast<double>(r.passed) / static_cast<double>(r.trials) : 0.0;
}

// Plot coordinates are in px of a fixed viewBox; the page scales the SVG to its column.
constexpr double plot_width = 560, label_width = 50, bar_span = 300;

std::string funnel_svg(const std::vector<RateReport>& rates) {
    constexpr double row = 30;
    const double height = row * static_cast<double>(rates.size()) + 24;
    std::ostringstream svg;
    svg << "<svg class=\"plot\" viewBox=\"0 0 " << plot_width << " " << height << "\" role=\"img\">"
        << "<title>The rates as a funnel, each with its Wilson 95 % interval</title>";
    for (std::size_t i = 0; i < rates.size(); ++i) {
        const RateReport& r = rates[i];
        const double y = row * static_cast<double>(i) + 4;
        const double width = bar_span * rate_of(r);
        const double low = label_width + bar_span * r.interval.low, high = label_width + bar_span * r.interval.high;
        svg << "<text x=\"0\" y=\"" << y + 16 << "\" class=\"label\">" << xml_escaped(r.name) << "</text>"
            << "<rect x=\"" << label_width << "\" y=\"" << y << "\" width=\"" << number(width, 2)
            << "\" height=\"22\" class=\"bar\"/>"
            << "<line x1=\"" << number(low, 2) << "\" x2=\"" << number(high, 2) << "\" y1=\"" << y + 11 << "\" y2=\""
            << y + 11 << "\" class=\"whisker\"/>"
            << "<text x=\"" << label_width + bar_span + 8 << "\" y=\"" << y + 16 << "\">" << percent(rate_of(r)) << " ["
            << number(100 * r.interval.low, 0) << ", " << number(100 * r.interval.high, 0) << "] · " << r.passed << "/"
            << r.trials << "</text>";
    }
    const double axis = row * static_cast<double>(rates.size()) + 4;
    svg << "<line x1=\"" << label_width << "\" x2=\"" << label_width + bar_span << "\" y1=\"" << axis << "\" y2=\""
        << axis << "\" class=\"axis\"/>"
        << "<text x=\"" << label_width << "\" y=\"" << axis + 16 << "\">0 %</text>"
        << "<text x=\"" << label_width + bar_span - 36 << "\" y=\"" << axis + 16 << "\">100 %</text></svg>";
    return svg.str();
}

// A histogram of `values` in `bins` equal bins from 0 (every figure plotted is non-negative) to the largest value.
std::string histogram_svg(const std::vector<double>& values, const std::string& title, const std::string& unit) {
    if (values.empty()) return "<p class=\"none\">No trial reached this phase.</p>";
    constexpr std::size_t bins = 12;
    constexpr double height = 150, base = 120, left = 70, span = 460;
    const double top = std::max(*std::max_element(values.begin(), values.end()), 1e-9);
    std::vector<std::size_t> counts(bins, 0);
    for (const double v : values) {
        ++counts[std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, v) / top * static_cast<double>(bins)))];
    }
    const double most = static_cast<double>(*std::max_element(counts.begin(), counts.end()));
    std::ostringstream svg;
    svg << "<svg class=\"plot\" viewBox=\"0 0 " << plot_width << " " << height << "\" role=\"img\"><title>"
        << xml_escaped(title) << "</title>";
    const double bar = span / static_cast<double>(bins);
    for (std::size_t b = 0; b < bins; ++b) {
        const double h = 100.0 * static_cast<double>(counts[b]) / most;
        svg << "<rect x=\"" << number(left + bar * static_cast<double>(b) + 1, 2) << "\" y=\"" << number(base - h, 2)
            << "\" width=\"" << number(bar - 2, 2) << "\" height=\"" << number(h, 2) << "\" class=\"bar\"><title>"
            << counts[b] << " trials</title></rect>";
    }
    svg << "<line x1=\"" << left << "\" x2=\"" << left + span << "\" y1=\"" << base << "\" y2=\"" << base
        << "\" class=\"axis\"/><text x=\"" << left << "\" y=\"" << base + 16 << "\">0</text><text x=\""
        << left + span - 60 << "\" y=\"" << base + 16 << "\">" << number(top, 2) << " " << xml_escaped(unit)
        << "</text><text x=\"0\" y=\"14\">" << most << " trials</text></svg>";
    return svg.str();
}

std::string scatter_svg(const DatasetReport& d) {
    std::vector<std::pair<double, double>> points;
    for (const CandidateReport& c : d.candidates) {
        if (c.epsilon && c.trials > 0) points.emplace_back(*c.epsilon, static_cast<double>(c.successes) / c.trials);
    }
    if (points.empty()) return "<p class=\"none\">The dataset's candidates carry no ε.</p>";
    constexpr double height = 220, base = 190, left = 50, span = 480, rise = 170;
    // ε spans its own range: the candidates of one method often differ in the second digit only.
    double least = points.front().first, most = least;
    for (const auto& p : points) {
        least = std::min(least, p.first);
        most = std::max(most, p.first);
    }
    const double range = std::max(most - least, 1e-12);
    std::ostringstream svg;
    svg << "<svg class=\"plot\" viewBox=\"0 0 " << plot_width << " " << height
        << "\" role=\"img\"><title>Each candidate's ε against its simulated success rate</title>";
    for (const auto& [epsilon, success] : points) {
        svg << "<circle cx=\"" << number(left + span * (epsilon - least) / range, 2) << "\" cy=\""
            << number(base - rise * success, 2) << "\" r=\"4\" class=\"dot\"/>";
    }
    svg << "<line x1=\"" << left << "\" x2=\"" << left + span << "\" y1=\"" << base << "\" y2=\"" << base
        << "\" class=\"axis\"/><line x1=\"" << left << "\" x2=\"" << left << "\" y1=\"" << base - rise << "\" y2=\""
        << base << "\" class=\"axis\"/><text x=\"0\" y=\"" << base - rise + 4 << "\">100 %</text><text x=\"0\" y=\""
        << base << "\">0 %</text><text x=\"" << left << "\" y=\"" << base + 18 << "\">ε " << number(least, 4)
        << "</text><text x=\"" << left + span - 70 << "\" y=\"" << base + 18 << "\">ε " << number(most, 4)
        << "</text></svg>";
    return svg.str();
}

std::string outcome_table(const DatasetReport& d) {
    std::size_t total = 0;
    for (const auto& [code, count] : d.outcomes) total += static_cast<std::size_t>(count);
    std::ostringstream html;
    html << "<table><tr><th>phase</th><th>outcome</th><th>trials</th><th>share</th></tr>";
    for (const Phase phase : {Phase::prediction, Phase::reaching, Phase::holding, Phase::handling}) {
        for (const auto& [code, count] : d.outcomes) {
            const auto outcome = outcome_named(code);
            if (!outcome || phase_of(*outcome) != phase || *outcome == Outcome::success) continue;
            html << "<tr><td>" << name_of(phase) << "</td><td>" << xml_escaped(code) << "</td><td>" << count
                 << "</td><td>" << percent(total ? static_cast<double>(count) / static_cast<double>(total) : 0.0)
                 << "</td></tr>";
        }
    }
    const auto success = d.outcomes.find(name_of(Outcome::success));
    const int successes = success == d.outcomes.end() ? 0 : success->second;
    html << "<tr><td>—</td><td>SUCCESS</td><td>" << successes << "</td><td>"
         << percent(total ? static_cast<double>(successes) / static_cast<double>(total) : 0.0) << "</td></tr></table>";
    return html.str();
}

// The thesis' Table 3.1 describes each result by its split, clutter, gripper and sensing; a simulated evaluation
// has them by construction.
std::string setting_table(const EvaluationFile& e, const std::string& engine) {
    const Randomisation& r = e.randomisation;
    std::ostringstream html;
    html << "<table><tr><th>split</th><th>clutter</th><th>gripper</th><th>sensing</th></tr><tr><td>object-wise ("
         << xml_escaped(e.mesh.filename().string()) << ")</td><td>isolated object, "
         << (e.support ? "resting on a table" : "floating, no support") << "</td><td>"
         << xml_escaped(e.gripper.stem().string()) << "</td><td>simulated (" << xml_escaped(engine)
         << "): the object's mesh and pose, with a localisation error of σ " << number(r.position_sigma_mm, 1)
         << " mm and " << number(r.rotation_sigma_deg, 1) << "°</td></tr></table>"
         << "<p>Friction μ " << number(r.friction_low, 2) << "–" << number(r.friction_high, 2) << ", mass "
         << (e.mass_given ? number(r.mass_low_kg, 3) + "–" + number(r.mass_high_kg, 3) + " kg"
                          : std::string("from water's density × the mesh's volume"))
         << ", " << e.trials << " trials per candidate, seed " << e.seed << ", stages up to " << name_of(e.last_stage)
         << ". Hold " << number(e.protocol.hold_s, 1) << " s after a " << number(e.protocol.lift_m * 1000, 0)
         << " mm lift with slip under " << number(e.protocol.max_slip_mm, 1) << " mm; handling ±"
         << number(e.protocol.rotation_deg, 0) << "° and tugs of " << number(e.protocol.tug_g, 1) << " g.</p>";
    return html.str();
}

std::string candidate_table(const DatasetReport& d) {
    std::ostringstream html;
    html << "<table><tr><th>candidate</th><th>ε</th><th>predicted</th><th>success</th><th>outcomes</th></tr>";
    for (const CandidateReport& c : d.candidates) {
        std::string outcomes;
        for (const auto& [code, count] : c.outcomes) {
            outcomes += (outcomes.empty() ? "" : ", ") + code + " " + std::to_string(count);
        }
        html << "<tr><td>" << xml_escaped(c.id) << "</td><td>" << (c.epsilon ? number(*c.epsilon, 5) : "—")
             << "</td><td>" << (c.predicted ? "yes" : "no") << "</td><td>" << c.successes << "/" << c.trials
             << "</td><td>" << xml_escaped(outcomes) << "</td></tr>";
    }
    html << "</table>";
    return html.str();
}

// GPT as measured by the commands that did the work: the synthesis when the evaluation ran it, the selection when
// one chose the candidates, and the trials themselves.
std::string times_table(const DatasetReport& d) {
    std::ostringstream html;
    html << "<table><tr><th>figure</th><th>value</th></tr>";
    if (d.synthesis) {
        const Synthesised& s = *d.synthesis;
        html << "<tr><td>Offline-GPT: <code>" << xml_escaped(s.plugin) << "</code> made " << s.candidates
             << " candidates (<code>" << xml_escaped(s.job.filename().string()) << "</code>)</td><td>"
             << number(s.seconds, 2) << " s wall, " << number(s.cpu_seconds, 2) << " s CPU</td></tr>"
             << "<tr><td>Offline-GPT per candidate</td><td>" << number(s.seconds_per_candidate() * 1000.0, 2)
             << " ms wall, " << number(s.cpu_seconds_per_candidate() * 1000.0, 2) << " ms CPU</td></tr>";
    }
    if (d.selection) {
        html << "<tr><td>Run-GPT: the selection of these " << d.selection->ranking.size() << " candidates</td><td>"
             << number(d.selection->seconds * 1000.0, 2) << " ms</td></tr>";
    }
    html << "<tr><td>evaluation, per trial (one core, wall clock)</td><td>" << number(d.seconds_per_trial * 1000.0, 1)
         << " ms</td></tr><tr><td>evaluation, all trials</td><td>" << number(d.run_seconds, 2) << " s</td></tr></table>"
         << "<p>"
         << (d.synthesis ? ""
                         : "Offline-GPT is measured when the evaluation runs the synthesis job "
                           "(<code>synthesis:</code>); for a dataset made earlier it is what "
                           "<code>grasp synth</code> reported. ")
         << "Every method of this project runs on the CPU: CPU-GPT is the figure above, and there is no GPU-GPT.</p>";
    return html.str();
}

std::string real_section(const RealTrials& real) {
    std::ostringstream html;
    html << "<h3>Real trials</h3><p>" << real.trials << " trials from " << real.logs.size() << " log"
         << (real.logs.size() == 1 ? "" : "s") << ":";
    for (const auto& log : real.logs) html << " <code>" << xml_escaped(log.filename().string()) << "</code>";
    html << ".</p>" << funnel_svg(real.rates)
         << "<table><tr><th>stage</th><th>candidates both judged</th><th>simulator agrees with the robot</th>"
            "<th>analytic agrees with the robot</th></tr>";
    for (const Agreement& a : real.agreement) {
        const auto share = [&](int agrees) {
            return std::to_string(agrees) + "/" + std::to_string(a.candidates) +
                   (a.candidates ? " (" + percent(static_cast<double>(agrees) / a.candidates) + ")" : "");
        };
        html << "<tr><td>" << xml_escaped(a.rate) << "</td><td>" << a.candidates << "</td><td>"
             << share(a.simulated_agrees) << "</td><td>" << share(a.analytic_agrees) << "</td></tr>";
    }
    html << "</table>";
    if (!real.unknown_candidates.empty()) {
        html << "<p>Not in the dataset, so not compared:";
        for (const std::string& id : real.unknown_candidates) html << " " << xml_escaped(id);
        html << ".</p>";
    }
    return html.str();
}

constexpr const char* style = R"(body{font:14px/1.45 system-ui,sans-serif;max-width:760px;margin:2em auto;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}h3{font-size:1em}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ddd;padding:2px 8px;text-align:left}
th{background:#f3f3f3}.plot{width:100%;height:auto;font-size:12px}.bar{fill:#4a7fb5}.dot{fill:#c0504d;opacity:.7}
.whisker{stroke:#222;stroke-width:2}.axis{stroke:#888}.label{font-weight:bold}.none{color:#777})";

}  // namespace

std::string html_report(const Report& report, const EvaluationFile& evaluation) {
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\"><head><meta charset=\"utf-8\"/>"
         << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\"/>"
         << "<title>Evaluation: " << xml_escaped(evaluation.file.filename().string()) << "</title><style>" << style
         << "</style></head><body><h1>Evaluation of " << xml_escaped(evaluation.file.filename().string()) << "</h1>"
         << "<p>By the evaluation standard: each rate counts the trials that passed its phase and every phase before "
            "it. Intervals are Wilson's at 95 %.</p>";
    for (const DatasetReport& d : report.datasets) {
        html << "<section><h2>" << xml_escaped(d.dataset.filename().string()) << "</h2>"
             << "<h3>Setting (the columns of Table 3.1)</h3>" << setting_table(evaluation, report.engine)
             << "<h3>The funnel</h3>" << funnel_svg(d.rates) << "<h3>Outcome codes by phase</h3>" << outcome_table(d)
             << "<h3>Slip in the hand at the end of the hold</h3>"
             << histogram_svg(d.hold_slip_mm, "Hold slip of every trial that held", "mm")
             << "<h3>The largest tug survived</h3>"
             << histogram_svg(d.largest_tug_g, "Largest tug of every trial that reached handling", "g")
             << "<h3>Time to drop, from the lift's start</h3>"
             << histogram_svg(d.time_to_drop_s, "Time to drop of every trial that dropped", "s")
             << "<h3>ε against simulated success</h3>" << scatter_svg(d) << "<p>Spearman's ρ: "
             << (d.epsilon_rank_correlation ? number(*d.epsilon_rank_correlation, 2) : std::string("—"))
             << " over the candidates with ε.</p>"
             << "<h3>Prediction times</h3>" << times_table(d) << (d.real ? real_section(*d.real) : std::string())
             << "<h3>Candidates</h3>" << candidate_table(d) << "</section>";
    }
    html << "</body></html>\n";
    return html.str();
}

}  // namespace grasp::evaluation
