#include "onnx_model.hpp"

#include <filesystem>
#include <fstream>

#include "stegnav/core/error.hpp"

namespace stegnav::perception {
namespace {

// OpenCV's own message without its "OpenCV(4.6.0) file:line: error: (-2:...)" preamble
std::string short_message(const cv::Exception& e) { return e.err.empty() ? std::string(e.what()) : e.err; }

}  // namespace

cv::dnn::Net load_onnx_model(const std::string& path, const std::string& what) {
  std::error_code error;
  if (path.empty()) throw Error(cat(what, ": no model file given"));
  if (!std::filesystem::is_regular_file(path, error)) throw Error(cat(path, ": ", what, ": no such file"));
  if (!std::ifstream(path, std::ios::binary)) throw Error(cat(path, ": ", what, ": cannot open file"));
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    throw Error(cat(path, ": ", what, ": not a readable ONNX model: ", short_message(e)));
  }
  if (net.empty()) throw Error(cat(path, ": ", what, ": not a readable ONNX model"));
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  return net;
}

std::vector<cv::Mat> run_onnx_model(cv::dnn::Net* net, const cv::Mat& blob, const std::string& path) {
  std::vector<cv::Mat> outputs;
  try {
    net->setInput(blob);
    net->forward(outputs, net->getUnconnectedOutLayersNames());
  } catch (const cv::Exception& e) {
    throw Error(cat(path, ": running the model on an input of shape ", shape_text(blob),
                    " failed: ", short_message(e)));
  }
  return outputs;
}

std::string shape_text(const cv::Mat& blob) {
  std::string text = "[";
  for (int d = 0; d < blob.dims; ++d) text += cat(d == 0 ? "" : ", ", blob.size[d]);
  return text + "]";
}

}  // namespace stegnav::perception
