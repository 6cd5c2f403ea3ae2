#include "stegnav/results/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::results {
namespace {

const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};
const cv::Scalar kInk(30, 30, 30), kGrid(225, 225, 225);
constexpr int kChartFont = cv::FONT_HERSHEY_SIMPLEX;

void text_centred(cv::Mat& image, const std::string& text, cv::Point centre, double scale, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kChartFont, scale, thickness, &baseline);
  cv::putText(image, text, {centre.x - size.width / 2, centre.y + size.height / 2}, kChartFont, scale, kInk, thickness,
              cv::LINE_AA);
}

// a round number >= value for the axis top: 1, 2, 5 times a power of ten
double nice_ceiling(double value) {
  if (value <= 0.0) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : {1.0, 2.0, 5.0, 10.0}) {
    if (step * power >= value) return step * power;
  }
  return 10.0 * power;
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), std::fabs(value - std::round(value)) < 1e-9 ? "%.0f" : "%.1f", value);
  return text;
}

}  // namespace

void write_bar_chart(const std::string& path, const BarChart& chart) {
  STEGNAV_CHECK(chart.values.size() == chart.series_labels.size(), "a value row per series");
  for (const std::vector<double>& row : chart.values) {
    STEGNAV_CHECK(row.size() == chart.group_labels.size(), "a value per group");
  }
  cv::Mat image(chart.height_px, chart.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 80, right = 20, top = 60, bottom = 70;
  const int legend_h = 22 * static_cast<int>((chart.series_labels.size() + 3) / 4);
  const cv::Rect plot(left, top + legend_h, chart.width_px - left - right, chart.height_px - top - legend_h - bottom);

  double data_max = 0.0;
  for (const std::vector<double>& row : chart.values) {
    for (double v : row) data_max = std::max(data_max, v);
  }
  const double y_max = chart.y_max > 0.0 ? chart.y_max : nice_ceiling(data_max * 1.1);
  const auto y_of = [&](double v) { return plot.y + plot.height - static_cast<int>(std::lround(v / y_max * plot.height)); };

  // title, y ticks with grid lines, axes
  text_centred(image, chart.title, {chart.width_px / 2, 22}, 0.7, 2);
  for (int i = 0; i <= 5; ++i) {
    const double v = y_max * i / 5.0;
    const int y = y_of(v);
    cv::line(image, {plot.x, y}, {plot.x + plot.width, y}, kGrid, 1);
    cv::putText(image, number_text(v), {8, y + 5}, kChartFont, 0.45, kInk, 1, cv::LINE_AA);
  }
  cv::putText(image, chart.y_label, {8, plot.y - 10}, kChartFont, 0.45, kInk, 1, cv::LINE_AA);
  cv::line(image, {plot.x, plot.y}, {plot.x, plot.y + plot.height}, kInk, 1);
  cv::line(image, {plot.x, plot.y + plot.height}, {plot.x + plot.width, plot.y + plot.height}, kInk, 1);

  // the bars, group by group, each with its value above it
  const size_t groups = std::max<size_t>(1, chart.group_labels.size());
  const size_t series = std::max<size_t>(1, chart.series_labels.size());
  const double group_w = double(plot.width) / groups;
  const double bar_w = group_w * 0.8 / series;
  for (size_t g = 0; g < chart.group_labels.size(); ++g) {
    const double x0 = plot.x + g * group_w + group_w * 0.1;
    for (size_t s = 0; s < chart.series_labels.size(); ++s) {
      const double v = std::clamp(chart.values[s][g], 0.0, y_max);
      const cv::Point a(static_cast<int>(x0 + s * bar_w) + 1, y_of(v));
      const cv::Point b(static_cast<int>(x0 + (s + 1) * bar_w) - 1, plot.y + plot.height);
      cv::rectangle(image, a, b, kPalette[s % std::size(kPalette)], cv::FILLED);
      text_centred(image, number_text(chart.values[s][g]), {(a.x + b.x) / 2, a.y - 9}, 0.38);
    }
    text_centred(image, chart.group_labels[g], {static_cast<int>(plot.x + (g + 0.5) * group_w), plot.y + plot.height + 20},
                 0.42);
  }
  // the legend, four entries a row
  for (size_t s = 0; s < chart.series_labels.size(); ++s) {
    const int x = left + static_cast<int>(s % 4) * (plot.width / 4);
    const int y = top + 22 * static_cast<int>(s / 4) - 10;
    cv::rectangle(image, {x, y - 10}, {x + 14, y + 2}, kPalette[s % std::size(kPalette)], cv::FILLED);
    cv::putText(image, chart.series_labels[s], {x + 20, y + 1}, kChartFont, 0.45, kInk, 1, cv::LINE_AA);
  }
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw Error(cat(path, ": cannot write PNG: ", e.what()));
  }
  if (!written) throw Error(cat(path, ": cannot write PNG"));
}

}  // namespace stegnav::results
