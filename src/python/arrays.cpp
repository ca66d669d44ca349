#include "python/arrays.hpp"

#include <cmath>

namespace gaitlab::python {

JointRows joint_rows(const py::handle& object, const std::string& name) {
  if (!py::isinstance<py::array>(object)) {
    throw py::value_error(name + ": expected a numpy array of shape (n, 5), got " +
                          std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  const py::array array = py::reinterpret_borrow<py::array>(object);
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error(name + ": dtype " + std::string(py::str(array.dtype())) +
                          " is not a real number type (use float64)");
  }
  JointRows out;
  if (array.ndim() == 1 && array.shape(0) == 5) {
    out.single = true;
  } else if (!(array.ndim() == 2 && array.shape(1) == 5)) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < array.ndim(); ++d) {
      shape += (d ? ", " : "") + std::to_string(array.shape(d));
    }
    throw py::value_error(name + ": shape " + shape + (array.ndim() == 1 ? ",)" : ")") +
                          " is not (n, 5) or (5,): one column per joint th1, th2, th3, th4, th6");
  }
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  const auto n = static_cast<std::size_t>(out.single ? 1 : array.shape(0));
  const double* data = values.data();
  out.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      const double v = data[i * 5 + static_cast<std::size_t>(j)];
      if (!std::isfinite(v)) {
        throw py::value_error(name + ": row " + std::to_string(i) + ", column " +
                              std::to_string(j) + " is " + std::to_string(v) +
                              ", not a finite number");
      }
      out.rows[i][j] = v;
    }
  }
  return out;
}

py::array_t<double> joint_array(const std::vector<Vector5>& rows, bool single) {
  if (single) {
    py::array_t<double> a(5);
    for (Eigen::Index j = 0; j < 5; ++j) a.mutable_at(j) = rows.at(0)[j];
    return a;
  }
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), py::ssize_t{5}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (Eigen::Index j = 0; j < 5; ++j) m(static_cast<py::ssize_t>(i), j) = rows[i][j];
  }
  return a;
}

py::array_t<double> number_array(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> point_array(const std::vector<Vector2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = points[i].x();
    m(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return a;
}

}  // namespace gaitlab::python
