// NumPy and SciPy views of the solver's vectors and matrices (copies, owned by Python).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace rfem::python {

namespace py = pybind11;

/// A 1-D float64 array of `v`.
py::array_t<double> toArray(const std::vector<double>& v);
/// A 2-D float64 array (C order) of `m`.
py::array_t<double> toArray(const Eigen::MatrixXd& m);
/// A scipy.sparse.csr_matrix of `m` (raises ImportError without SciPy).
py::object toScipyCsr(const Eigen::SparseMatrix<double>& m);
/// The values of a 1-D array-like of exactly `size` float64 values; raises ValueError naming
/// `what` and both sizes otherwise.
std::vector<double> vectorOf(const py::handle& values, size_t size, const char* what);

}  // namespace rfem::python
