// The evaluation's report as one self-contained page (docs/evaluation.md, "The report"): the funnel of the four rates
// with their intervals, the outcome codes by phase, the slip, tug and drop-time distributions, ε against simulated
// success, the prediction times and the Table 3.1 columns. Plots are inline SVG; the page loads nothing and runs no
// script, so it opens offline and from a mail attachment. It is also well-formed XML, which its tests rely on.
#pragma once

#include <grasp/evaluation/evaluation.hpp>

#include <string>

namespace grasp::evaluation {

std::string html_report(const Report& report, const EvaluationFile& evaluation);

}  // namespace grasp::evaluation
