// bipedgen.models.<model>: every generated model of the paper's robot (the generator's Traits type list,
// <bipedgen/paper_biped/models.hpp>), with the functions its header offers, found by argument-dependent
// lookup as the runtime's `biped eval` finds them. The calls take nanoseconds: they keep the GIL.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "biped/batch/batch_dynamics.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"
#include "python_inputs.hpp"

namespace bipedgen_python {
namespace {

template <class Model>
struct Bind {
  using K = typename Model::template Constants<double>;
  using V = typename Model::template Vector<double>;
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

  // A state vector: exactly dof numbers, as `biped eval` asks.
  static V vector_of(const Array& values, const char* name) {
    if (values.ndim() != 1 || values.shape(0) != Model::dof) {
      throw bipedgen::InputError(
          std::string(name) + ": model " + Model::name + " has " + std::to_string(Model::dof) + " coordinates, got an array of shape " +
          std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(values.shape(), values.shape() + values.ndim()))))));
    }
    return Eigen::Map<const V>(values.data());
  }

  // The model's constants from a Constants object, or from parameters (None, path, dict, Parameters).
  static K constants_from(const py::handle& source) {
    if (py::isinstance<K>(source)) return source.cast<K>();
    return biped::constants_of<Model>(parameters_from(source));
  }

  static std::vector<std::string> names(const char* const* list, int n) { return {list, list + n}; }

  static std::string shape_of(const Array& a) {
    return py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))));
  }

  // (H, c, G) at n states, the rows of q and qd (n x dof): transposed into the batch's
  // structure-of-arrays layout, evaluated without the GIL, returned as n x dof x dof, n x dof, n x dof.
  static py::tuple dynamics_batch(const py::object& p, const Array& q, const Array& qd) {
    constexpr py::ssize_t N = Model::dof;
    if (q.ndim() != 2 || q.shape(1) != N || qd.ndim() != 2 || qd.shape(0) != q.shape(0) || qd.shape(1) != N)
      throw bipedgen::InputError(std::string("dynamics_batch: model ") + Model::name + " needs q and qd of shape (n, " + std::to_string(N) +
                                 "), one state per row; got q " + shape_of(q) + ", qd " + shape_of(qd));
    const biped::BatchDynamics<Model> batch(parameters_from(p));
    const py::ssize_t n = q.shape(0);
    const auto states = static_cast<size_t>(n), values = static_cast<size_t>(N) * states;
    std::vector<double> qs(values), qds(values), H(static_cast<size_t>(N) * values), c(values), G(values);
    const auto qv = q.unchecked<2>(), qdv = qd.unchecked<2>();
    for (py::ssize_t s = 0; s < n; ++s)
      for (py::ssize_t i = 0; i < N; ++i) {
        qs[static_cast<size_t>(i * n + s)] = qv(s, i);
        qds[static_cast<size_t>(i * n + s)] = qdv(s, i);
      }
    {
      const py::gil_scoped_release unlocked;
      batch(qs, qds, H, c, G);
    }
    py::array_t<double> H_out({n, N, N}), c_out({n, N}), G_out({n, N});
    auto Hv = H_out.mutable_unchecked<3>();
    auto cv = c_out.mutable_unchecked<2>(), Gv = G_out.mutable_unchecked<2>();
    for (py::ssize_t s = 0; s < n; ++s)
      for (py::ssize_t i = 0; i < N; ++i) {
        cv(s, i) = c[static_cast<size_t>(i * n + s)];
        Gv(s, i) = G[static_cast<size_t>(i * n + s)];
        for (py::ssize_t j = 0; j < N; ++j) Hv(s, i, j) = H[static_cast<size_t>((i * N + j) * n + s)];
      }
    return py::make_tuple(H_out, c_out, G_out);
  }

  // A generated function of the state, bound as f(params, q[, qd[, x]]): params as constants_from takes them.
  template <class F>
  static void def_q(py::module_& m, const char* name, F f, const char* doc) {
    m.def(
        name, [f](const py::object& p, const Array& q) { return f(constants_from(p), vector_of(q, "q")); }, py::arg("params"), py::arg("q"),
        doc);
  }
  template <class F>
  static void def_q_qd(py::module_& m, const char* name, F f, const char* doc) {
    m.def(
        name,
        [f](const py::object& p, const Array& q, const Array& qd) { return f(constants_from(p), vector_of(q, "q"), vector_of(qd, "qd")); },
        py::arg("params"), py::arg("q"), py::arg("qd"), doc);
  }
  template <class F>
  static void def_q_qd_x(py::module_& m, const char* name, const char* x, F f, const char* doc) {
    m.def(
        name,
        [f, x](const py::object& p, const Array& q, const Array& qd, const Array& third) {
          return f(constants_from(p), vector_of(q, "q"), vector_of(qd, "qd"), vector_of(third, x));
        },
        py::arg("params"), py::arg("q"), py::arg("qd"), py::arg(x), doc);
  }

  static void bind(py::module_& models) {
    py::module_ m = models.def_submodule(Model::name);
    m.doc() = std::string("The generated model '") + Model::name + "' of " + Model::robot + ": coordinates " +
              [] {
                std::string s;
                for (int i = 0; i < Model::dof; ++i) s += (i > 0 ? ", " : "") + std::string(Model::coordinate_names[i]);
                return s;
              }() +
              " (d: rack travel in m, th: angles in rad). Every function takes params first: a Constants object "
              "(constants(params), fastest), or anything load_parameters accepts.";
    m.attr("name") = Model::name;
    m.attr("dof") = Model::dof;
    m.attr("coordinate_names") = names(Model::coordinate_names, Model::dof);
    m.attr("body_names") = names(Model::body_names, Model::bodies);
    m.attr("point_names") = names(Model::point_names, Model::points);
    m.attr("has_zmp") = Model::has_zmp;
    m.attr("constraint_names") = std::vector<std::string>(Model::constraint_names.begin(), Model::constraint_names.end());

    (void)py::class_<K>(m, "Constants",
                        "The model's constants for one parameter set (the combinations of masses, lengths and inertias "
                        "its functions use); compute once with constants(params), pass to every call.");
    m.def(
        "constants", [](const py::object& p) { return constants_from(p); }, py::arg("params") = py::none(),
        "The model's constants for a parameter set (None: the bundled robot; a path; a dict; Parameters).");
    m.def(
        "dynamics",
        [](const py::object& p, const Array& q, const Array& qd) {
          typename Model::template Matrix<double> H;
          V c, G;
          dynamics(constants_from(p), vector_of(q, "q"), vector_of(qd, "qd"), H, c, G);
          return std::make_tuple(H, c, G);
        },
        py::arg("params"), py::arg("q"), py::arg("qd"),
        "(H, c, G) of H(q) qdd + c(q, qd) + G(q) = tau: the mass matrix H (kg m^2, kg m, kg by coordinate), the Coriolis and "
        "centrifugal vector c and the gravity vector G (N m for angles, N for rack travel), by Lagrange.");
    m.def("dynamics_batch", &dynamics_batch, py::arg("params"), py::arg("q"), py::arg("qd"),
          "dynamics at many states in one call: q and qd of shape (n, dof), one state per row; returns (H, c, G) of shapes "
          "(n, dof, dof), (n, dof), (n, dof), equal to dynamics() row by row. params: anything load_parameters accepts (not "
          "a Constants object). Evaluated by the runtime's batch (SIMD packs where the build's vector width has 4 lanes or "
          "more), without the GIL.");
    def_q(
        m, "H", [](const K& k, const V& q) { return H(k, q); }, "The mass matrix H(q), symmetric positive definite (dof x dof).");
    def_q_qd(
        m, "c", [](const K& k, const V& q, const V& qd) { return c(k, q, qd); },
        "The Coriolis and centrifugal vector c(q, qd) = C(q, qd) qd.");
    def_q_qd(
        m, "C", [](const K& k, const V& q, const V& qd) { return C(k, q, qd); },
        "The Christoffel matrix C(q, qd): c = C qd, and dH/dt - 2 C is skew-symmetric.");
    def_q(
        m, "G", [](const K& k, const V& q) { return G(k, q); }, "The gravity vector G(q) = dP/dq.");
    def_q_qd(
        m, "T", [](const K& k, const V& q, const V& qd) { return T(k, q, qd); },
        "Kinetic energy T(q, qd) in J, from the bodies' centre-of-mass velocities.");
    def_q(
        m, "P", [](const K& k, const V& q) { return P(k, q); }, "Potential energy P(q) in J (gravity).");
    def_q_qd_x(
        m, "inverse_dynamics", "qdd", [](const K& k, const V& q, const V& qd, const V& qdd) { return inverse_dynamics(k, q, qd, qdd); },
        "The generalised forces tau = H qdd + c + G (N m for angles, N for rack travel) for accelerations qdd.");
    def_q_qd_x(
        m, "forward_dynamics", "tau", [](const K& k, const V& q, const V& qd, const V& tau) { return forward_dynamics(k, q, qd, tau); },
        "The accelerations qdd = H^-1 (tau - c - G) for generalised forces tau.");
    def_q(
        m, "com_positions", [](const K& k, const V& q) { return com_positions(k, q); },
        "The bodies' centres of mass (m), a 2 x bodies array of x (forward) and y (up), in body_names' order.");
    def_q_qd_x(
        m, "com_accelerations", "qdd", [](const K& k, const V& q, const V& qd, const V& qdd) { return com_accelerations(k, q, qd, qdd); },
        "The bodies' centre-of-mass accelerations (m/s^2), 2 x bodies.");
    def_q(
        m, "point_positions", [](const K& k, const V& q) { return point_positions(k, q); },
        "The named points (m), 2 x points, in point_names' order (joints, circle centres, soles).");
    if constexpr (Model::has_zmp) {
      def_q_qd_x(
          m, "x_zmp", "qdd", [](const K& k, const V& q, const V& qd, const V& qdd) { return x_zmp(k, q, qd, qdd); },
          "The zero-moment point's x (m, from the model's origin on the ground): zmp_moment / zmp_vertical_force, where "
          "the ground's reaction has no moment about the point.");
      def_q_qd_x(
          m, "zmp_moment", "qdd", [](const K& k, const V& q, const V& qd, const V& qdd) { return zmp_moment(k, q, qd, qdd); },
          "The numerator of x_zmp (N m).");
      def_q_qd_x(
          m, "zmp_vertical_force", "qdd",
          [](const K& k, const V& q, const V& qd, const V& qdd) { return zmp_vertical_force(k, q, qd, qdd); },
          "The ground's vertical reaction on the bodies (N), x_zmp's denominator.");
    }
  }
};

template <class... Models>
void bind_all(py::module_& models, std::tuple<Models...>* /*type list*/) {
  (Bind<Models>::bind(models), ...);
  models.attr("names") = std::vector<std::string>{Models::name...};
}

}  // namespace

void bind_models(py::module_& m) {
  py::module_ models = m.def_submodule("models", "The generated models of the paper's robot, one submodule each.");
  bind_all(models, static_cast<bipedgen::paper_biped::Models*>(nullptr));
}

}  // namespace bipedgen_python
