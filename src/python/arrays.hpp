// numpy arrays at the Python border: (n, 5) joint arrays in, with their
// shape, dtype and finiteness checked and named, and the lab's vectors out.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "model/types.hpp"

namespace gaitlab::python {

namespace py = pybind11;

// An array of five-vectors: shape (n, 5), or (5,) for one.
struct JointRows {
  std::vector<Vector5> rows;
  bool single = false;  // the input was one (5,) vector
};

// Throws py::value_error naming `name` unless `array` is a real (float or
// integer) array of shape (n, 5) or (5,) whose every value is finite.
JointRows joint_rows(const py::handle& array, const std::string& name);

// Rows back as (n, 5) float64, or (5,) when `single`.
py::array_t<double> joint_array(const std::vector<Vector5>& rows, bool single);
// A column of numbers as a float64 array.
py::array_t<double> number_array(const std::vector<double>& values);
// Points (x, y) as (n, 2).
py::array_t<double> point_array(const std::vector<Vector2>& points);

}  // namespace gaitlab::python
