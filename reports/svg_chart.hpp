#pragma once
#include <string>
#include <vector>

namespace msh::reports {

/// One series of a grouped bar chart: a value per category.
struct BarSeries {
  std::string name;            // legend text
  std::string css_class;       // added to each bar's class, e.g. "completed"
  std::string color;           // fill, e.g. "#2f7ed8"
  std::vector<double> values;  // one per category
};

/// A grouped bar chart (categories along x, one bar per series in each group).
struct BarChartSpec {
  std::string id;       // id of the <svg>
  std::string title;    // drawn above the plot
  std::string x_label;  // axis titles
  std::string y_label;
  std::vector<std::string> categories;  // x tick labels
  std::vector<BarSeries> series;
  int width = 640;   // [px]
  int height = 340;  // [px]
};

/// Renders a grouped bar chart as inline SVG with axes, ticks, gridlines, legend and a value
/// label on each bar. Each bar is a <rect class="bar <css_class>" data-series data-category
/// data-value> so tests and scripts can read it. Text is escaped.
std::string svg_bar_chart(const BarChartSpec& spec);

/// Equal-width bins over values: bin k covers [lo + k·width, lo + (k+1)·width).
struct Histogram {
  double lo = 0.0;                  // left edge of the first bin
  double width = 1.0;               // bin width (a 1-2-5 "nice" number)
  std::vector<std::size_t> counts;  // one per bin
};

/// Bins values with a nice bin width giving about `target_bins` bins (0 values → no bins).
Histogram make_histogram(const std::vector<double>& values, int target_bins = 12);

/// A histogram chart.
struct HistogramSpec {
  std::string id;
  std::string title;
  std::string x_label;
  std::string y_label = "trials";
  std::string color = "#5b8def";
  std::vector<double> values;
  int width = 520;
  int height = 260;
};

/// Renders a histogram as inline SVG (<rect class="hist-bar" data-lo data-hi data-count>),
/// with numeric x ticks at bin edges. With no values, a short "no data" SVG.
std::string svg_histogram(const HistogramSpec& spec);

/// A 1-2-5 step so that [0, max] is covered in about `ticks` steps (max ≤ 0 → 1).
double nice_step(double max, int ticks);

/// Formats an SVG coordinate ("%.2f", no trailing zeros).
std::string svg_num(double v);

}  // namespace msh::reports
