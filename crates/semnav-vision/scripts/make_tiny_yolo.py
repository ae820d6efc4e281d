#!/usr/bin/env python3
"""Writes tests/data/yolo-tiny.onnx: a constant "YOLOv8" whose output, [1, 4 + 3 classes, 64 anchors],
holds a few boxes known exactly, and tests/data/yolo-tiny.json: the boxes decoding and non-maximum
suppression must give (input pixels, best score first).

The graph takes the usual input `images` [1, 3, 640, 640] and adds 0 x its mean to a constant, so the
input is used but does not change the output. Needs only the `onnx` and `numpy` packages:

    python3 -m venv /tmp/onnxgen && /tmp/onnxgen/bin/pip install onnx numpy
    /tmp/onnxgen/bin/python crates/semnav-vision/scripts/make_tiny_yolo.py
"""
import json
import pathlib

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

CLASSES = 3  # obstacle, goal, robot
ANCHORS = 64
SIDE = 640

# (class, score, cx, cy, w, h) in input pixels.
BOXES = [
    (0, 0.92, 320.0, 300.0, 80.0, 40.0),   # obstacle
    (0, 0.80, 323.0, 302.0, 78.0, 42.0),   # its weaker duplicate: suppressed
    (0, 0.70, 500.0, 250.0, 30.0, 120.0),  # a second obstacle, a long bar
    (1, 0.88, 150.0, 400.0, 24.0, 24.0),   # goal
    (1, 0.60, 320.0, 300.0, 20.0, 20.0),   # a goal inside the obstacle's box: another class, kept
    (2, 0.95, 200.0, 320.0, 60.0, 36.0),   # robot
    (1, 0.20, 400.0, 420.0, 20.0, 20.0),   # below the 0.25 threshold: dropped
]
KEPT = [0, 2, 3, 4, 5]


def main():
    out = np.zeros((1, 4 + CLASSES, ANCHORS), dtype=np.float32)
    rng = np.random.default_rng(6)
    # Background anchors: random boxes, scores far below any threshold.
    out[0, 0:2, :] = rng.uniform(0, SIDE, size=(2, ANCHORS))
    out[0, 2:4, :] = rng.uniform(4, 40, size=(2, ANCHORS))
    out[0, 4:, :] = rng.uniform(0, 0.05, size=(CLASSES, ANCHORS))
    for anchor, (cls, score, cx, cy, w, h) in zip([3, 10, 17, 29, 41, 50, 60], BOXES):
        out[0, 0:4, anchor] = [cx, cy, w, h]
        out[0, 4:, anchor] = 0.01
        out[0, 4 + cls, anchor] = score

    nodes = [
        helper.make_node("ReduceMean", ["images"], ["mean"], axes=[1, 2, 3], keepdims=0),
        helper.make_node("Reshape", ["mean", "shape111"], ["mean111"]),
        helper.make_node("Mul", ["mean111", "zero"], ["nothing"]),
        helper.make_node("Add", ["constant", "nothing"], ["output0"]),
    ]
    graph = helper.make_graph(
        nodes,
        "tiny-yolov8-layout",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, SIDE, SIDE])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, [1, 4 + CLASSES, ANCHORS])],
        initializer=[
            numpy_helper.from_array(out, "constant"),
            numpy_helper.from_array(np.array([1, 1, 1], dtype=np.int64), "shape111"),
            numpy_helper.from_array(np.array(0.0, dtype=np.float32), "zero"),
        ],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)], producer_name="semnav")
    model.ir_version = 8
    onnx.checker.check_model(model)
    data = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data"
    data.mkdir(parents=True, exist_ok=True)
    onnx.save(model, data / "yolo-tiny.onnx")
    kept = sorted((BOXES[i] for i in KEPT), key=lambda b: -b[1])
    expected = [
        {"class_id": c, "score": s, "center_px": [x, y], "size_px": [w, h]} for (c, s, x, y, w, h) in kept
    ]
    (data / "yolo-tiny.json").write_text(
        json.dumps({"input_px": SIDE, "classes": CLASSES, "anchors": ANCHORS, "boxes": expected}, indent=2) + "\n"
    )


if __name__ == "__main__":
    main()
