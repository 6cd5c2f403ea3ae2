#pragma once
// Grouped bar charts as PNG (drawn with OpenCV, which stays out of this header):
// the error-category figure and the SR/SPL-per-modality figure.
#include <string>
#include <vector>

namespace stegnav::results {

struct BarChart {
  std::string title;                       // drawn above the plot
  std::string y_label;                     // e.g. "failed subtasks"
  std::vector<std::string> group_labels;   // one group of bars per label, along x
  std::vector<std::string> series_labels;  // one bar per series in each group (the legend)
  std::vector<std::vector<double>> values; // [series][group]
  double y_max = 0.0;                      // top of the y axis; 0 = from the data
  int width_px = 1000;                     // image width (in pixels)
  int height_px = 560;                     // image height (in pixels)
};

// Writes a PNG; throws stegnav::Error naming the file when it cannot.
void write_bar_chart(const std::string& path, const BarChart& chart);

}  // namespace stegnav::results
