#pragma once
// Loading an ONNX file with OpenCV DNN and running it, shared by the ONNX
// detector and the CLIP encoder (private to the perception stage: OpenCV
// stays out of the public headers).
#include <string>
#include <vector>

#include <opencv2/dnn.hpp>

namespace stegnav::perception {

// The network of `path`, on the CPU. Throws stegnav::Error
// "<path>: <what>: ..." when the file is missing, unreadable or not a model
// OpenCV can import.
cv::dnn::Net load_onnx_model(const std::string& path, const std::string& what);

// Runs `net` on `blob` (NCHW float) and returns every unconnected output (in
// OpenCV's layer order, which need not be the file's output order). Throws
// stegnav::Error naming `path` when OpenCV fails (e.g. the blob does not fit
// the model's input).
std::vector<cv::Mat> run_onnx_model(cv::dnn::Net* net, const cv::Mat& blob, const std::string& path);

// "[1, 84, 8400]": a blob's shape for messages.
std::string shape_text(const cv::Mat& blob);

}  // namespace stegnav::perception
