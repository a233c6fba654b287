#include "numpy_views.hpp"

#include <Eigen/SparseCore>

namespace rfem::python {

py::array_t<double> toArray(const std::vector<double>& v) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

py::array_t<double> toArray(const Eigen::MatrixXd& m) {
    py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
    auto view = out.mutable_unchecked<2>();
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
    return out;
}

py::object toScipyCsr(const Eigen::SparseMatrix<double>& m) {
    const Eigen::SparseMatrix<double, Eigen::RowMajor> csr(m);
    const auto nnz = static_cast<py::ssize_t>(csr.nonZeros());
    py::array_t<double> data(nnz);
    py::array_t<int> indices(nnz), indptr(static_cast<py::ssize_t>(csr.rows()) + 1);
    std::copy(csr.valuePtr(), csr.valuePtr() + nnz, data.mutable_data());
    std::copy(csr.innerIndexPtr(), csr.innerIndexPtr() + nnz, indices.mutable_data());
    std::copy(csr.outerIndexPtr(), csr.outerIndexPtr() + csr.rows() + 1, indptr.mutable_data());
    const py::object sparse = py::module_::import("scipy.sparse");
    return sparse.attr("csr_matrix")(py::make_tuple(data, indices, indptr),
                                     py::make_tuple(csr.rows(), csr.cols()));
}

std::vector<double> vectorOf(const py::handle& values, size_t size, const char* what) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!a || a.ndim() != 1 || static_cast<size_t>(a.size()) != size)
        throw py::value_error(std::string(what) + ": expected a 1-D array of " + std::to_string(size) + " numbers" +
                              (a ? ", got shape with " + std::to_string(a.size()) + " values" : ""));
    return std::vector<double>(a.data(), a.data() + a.size());
}

}  // namespace rfem::python
