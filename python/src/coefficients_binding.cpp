// windborne Python module: the flat-plate coefficients of the quasi-steady models
// (windborne/coefficients.h) as functions of NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "windborne/coefficients.h"

namespace py = pybind11;

namespace wb::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// f applied to every element of `x`, one output array per name, shaped like x
template <class F>
py::dict columns(const Array& x, std::initializer_list<const char*> names, F f)
{
	std::vector<py::array_t<double>> out;
	std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim());
	for (std::size_t k = 0; k < names.size(); ++k) out.emplace_back(shape);
	std::vector<double*> ptr;
	for (auto& a : out) ptr.push_back(a.mutable_data());
	const double* in = x.data();
	for (py::ssize_t i = 0; i < x.size(); ++i) f(in[i], ptr, i);
	py::dict d;
	std::size_t k = 0;
	for (const char* n : names) d[n] = out[k++];
	return d;
}

py::dict rotatingColumns(const RotatingCoefficients& c, const Array& omegaStar)
{
	return columns(omegaStar, {"CD_mean", "CL_mean", "CM_mean", "CD_rms", "CL_rms", "CM_rms"},
	               [&c](double w, std::vector<double*>& o, py::ssize_t i) {
		               const RotatingValues v = c.at(w);
		               o[0][i] = v.cd_mean;
		               o[1][i] = v.cl_mean;
		               o[2][i] = v.cm_mean;
		               o[3][i] = v.cd_rms;
		               o[4][i] = v.cl_rms;
		               o[5][i] = v.cm_rms;
	               });
}

}  // namespace

void bindCoefficients(py::module_& m)
{
	m.attr("CN90_DEFAULT") = kCn90Default;
	m.def("normal_force_coefficient", py::vectorize([](double alpha, double cn90) { return normalForceCoefficient(alpha, cn90); }),
	      py::arg("alpha"), py::arg("cn90") = kCn90Default,
	      "C_N(alpha) = C_N90 0.505 / (0.222 + 0.283 / |sin alpha|), C_N(0) = 0 [-]; alpha [rad] (Hoerner)");
	m.def("centre_of_pressure", py::vectorize([](double alpha) { return centreOfPressureRatio(alpha); }), py::arg("alpha"),
	      "centre-of-pressure offset over chord e/L = 0.75 |cos alpha| / (4 + pi |sin alpha|) [-], from the centroid "
	      "toward the upwind edge; alpha [rad]");
	m.def(
	    "static_coefficients",
	    [](const Array& alpha, double cn90) {
		    return columns(alpha, {"CN", "CD", "CL", "CM"}, [cn90](double a, std::vector<double*>& o, py::ssize_t i) {
			    const PlateCoefficients c = staticCoefficients(a, cn90);
			    o[0][i] = normalForceCoefficient(a, cn90);
			    o[1][i] = c.cd;
			    o[2][i] = c.cl;
			    o[3][i] = c.cm;
		    });
	    },
	    py::arg("alpha"), py::arg("cn90") = kCn90Default,
	    "static coefficients at angles of attack alpha [rad]: dict of arrays CN (normal force), CD = CN |sin a| (along the "
	    "relative wind), CL = CN cos a sgn(sin a) (along Z x w), CM = -CN (e/L) sgn(sin 2a) (about +Z, reference length L)");
	m.def("mean_static_drag", &meanStaticDrag, py::arg("cn90") = kCn90Default,
	      "cycle mean of CD over a full rotation, (1/2pi) int CD d alpha [-] (0.6314 for C_N90 = 1.17)");

	py::class_<RotatingCoefficients>(m, "RotatingCoefficients",
	                                 "Cycle-mean and rms coefficients of a plate rotating at |omega*| = |omega| L / V: the "
	                                 "ESTIMATE defaults (RotatingCoefficients()) or a CSV table (from_csv).")
	    .def(py::init<>())
	    .def_static("from_csv", &RotatingCoefficients::fromCsv, py::arg("path"),
	                "reads a table with the columns omega_star, CD_mean, CL_mean, CM_mean, CD_rms, CL_rms, CM_rms")
	    .def("at", &rotatingColumns, py::arg("omega_star"),
	         "dict of arrays CD_mean, CL_mean, CM_mean, CD_rms, CL_rms, CM_rms at |omega_star| [-]")
	    .def_property_readonly("is_estimate", &RotatingCoefficients::isEstimate)
	    .def_property_readonly("source", &RotatingCoefficients::source);
}

}  // namespace wb::python
