#!/usr/bin/env python3
"""Writes tiny ONNX models with known outputs for the perception tests.

  make_tiny_onnx.py detector OUT.onnx [--layout channels_first|anchors_first] [--seg]
  make_tiny_onnx.py encoder OUT.onnx

detector: a "YOLOv8-style" graph, input "images" [1, 3, 64, 64], whose
output does not depend on the pixels: Gemm(GlobalAveragePool(images), 0, b)
reshaped, i.e. the constant table DETECTOR_ANCHORS below laid out as
YOLOv8's [1, 4 + C, N] (channels_first) or transposed [1, N, 4 + C]
(anchors_first). With --seg the first output has 32 extra rows of mask
coefficients and a second output "protos" [1, 32, 16, 16] follows, as a
YOLOv8-seg export has (the detector ignores both).

encoder: input "pixels" [1, 3, 224, 224] -> GlobalAveragePool -> Flatten ->
MatMul(ENCODER_WEIGHTS) -> "embedding" [1, 4]: a channel mean mixed by a
fixed 3 x 4 matrix, so a test can compute the output by hand.

Needs the onnx module (Debian: python3-onnx); exits with 3 when it is missing.
The tables here are repeated in tests/perception/onnx_detector_test.cpp and
clip_encoder_test.cpp: change them together.
"""
import sys

try:
    import numpy as np
    import onnx
    from onnx import TensorProto, helper, numpy_helper
except ImportError as error:  # the tests skip on this exit code
    print(f"make_tiny_onnx: {error}", file=sys.stderr)
    sys.exit(3)

CLASSES = 3  # "chair", "sofa", "plant" in the tests
# cx, cy, w, h (input pixels) and the class scores of each anchor
DETECTOR_ANCHORS = [
    (20, 30, 16, 12, [0.90, 0.02, 0.01]),  # chair: kept
    (22, 31, 16, 12, [0.80, 0.03, 0.01]),  # chair overlapping the first: NMS drops it
    (22, 31, 16, 12, [0.05, 0.70, 0.01]),  # sofa at the same place: another class, kept
    (40, 40, 8, 8, [0.01, 0.02, 0.10]),    # plant below the threshold: dropped
    (48, 36, 10, 20, [0.01, 0.02, 0.60]),  # plant: kept
]
MASK_COEFFICIENTS = 32
ENCODER_WEIGHTS = [
    [1.0, 0.0, 0.5, 0.0],
    [0.0, 1.0, 0.5, 0.0],
    [0.0, 0.0, 1.0, 2.0],
]
OPSET = 11


def pooled_gemm(name, input_name, values, shape):
    """Nodes computing a tensor of `shape` equal to `values` from the input."""
    flat = np.asarray(values, dtype=np.float32).reshape(1, -1)
    size = flat.shape[1]
    inits = [
        numpy_helper.from_array(np.zeros((size, 3), np.float32), f"{name}_w"),
        numpy_helper.from_array(flat.reshape(size), f"{name}_b"),
        numpy_helper.from_array(np.asarray(shape, np.int64), f"{name}_shape"),
    ]
    nodes = [
        helper.make_node("GlobalAveragePool", [input_name], [f"{name}_pool"]),
        helper.make_node("Flatten", [f"{name}_pool"], [f"{name}_flat"], axis=1),
        helper.make_node("Gemm", [f"{name}_flat", f"{name}_w", f"{name}_b"], [f"{name}_gemm"], transB=1),
        helper.make_node("Reshape", [f"{name}_gemm", f"{name}_shape"], [name]),
    ]
    return nodes, inits


def detector(path, layout, seg):
    rows = 4 + CLASSES + (MASK_COEFFICIENTS if seg else 0)
    table = np.zeros((rows, len(DETECTOR_ANCHORS)), np.float32)  # [4 + C (+ 32), N]
    for n, (cx, cy, w, h, scores) in enumerate(DETECTOR_ANCHORS):
        table[0:4, n] = (cx, cy, w, h)
        table[4:4 + CLASSES, n] = scores
        if seg:
            table[4 + CLASSES:, n] = 0.5  # mask coefficients, ignored
    if layout == "anchors_first":
        table = table.T
    nodes, inits = pooled_gemm("output0", "images", table, (1,) + table.shape)
    outputs = [helper.make_tensor_value_info("output0", TensorProto.FLOAT, (1,) + table.shape)]
    if seg:
        proto_nodes, proto_inits = pooled_gemm(
            "protos", "images", np.full((MASK_COEFFICIENTS, 16, 16), 0.25, np.float32),
            (1, MASK_COEFFICIENTS, 16, 16))
        nodes += proto_nodes
        inits += proto_inits
        outputs.append(helper.make_tensor_value_info("protos", TensorProto.FLOAT,
                                                     (1, MASK_COEFFICIENTS, 16, 16)))
    graph = helper.make_graph(nodes, "tiny_yolov8", [
        helper.make_tensor_value_info("images", TensorProto.FLOAT, (1, 3, 64, 64))], outputs, inits)
    save(graph, path)


def encoder(path):
    weights = np.asarray(ENCODER_WEIGHTS, np.float32)
    nodes = [
        helper.make_node("GlobalAveragePool", ["pixels"], ["pool"]),
        helper.make_node("Flatten", ["pool"], ["flat"], axis=1),
        helper.make_node("MatMul", ["flat", "weights"], ["embedding"]),
    ]
    graph = helper.make_graph(
        nodes, "tiny_encoder",
        [helper.make_tensor_value_info("pixels", TensorProto.FLOAT, (1, 3, 224, 224))],
        [helper.make_tensor_value_info("embedding", TensorProto.FLOAT, (1, weights.shape[1]))],
        [numpy_helper.from_array(weights, "weights")])
    save(graph, path)


def save(graph, path):
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)],
                              producer_name="stegnav-tests")
    model.ir_version = 6
    onnx.checker.check_model(model)
    onnx.save(model, path)


def main(argv):
    if len(argv) < 3 or argv[1] not in ("detector", "encoder"):
        print(__doc__, file=sys.stderr)
        return 2
    kind, path, options = argv[1], argv[2], argv[3:]
    if kind == "encoder":
        encoder(path)
        return 0
    layout = "channels_first"
    if "--layout" in options:
        layout = options[options.index("--layout") + 1]
        if layout not in ("channels_first", "anchors_first"):
            print(f"make_tiny_onnx: unknown layout {layout}", file=sys.stderr)
            return 2
    detector(path, layout, "--seg" in options)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
