/// gaitlab._gaitlab: the compiled half of the Python package (see python/gaitlab/__init__.py).
#include <pybind11/pybind11.h>

#include "gaitlab/sim/simulate.h"
#include "module.h"

PYBIND11_MODULE(_gaitlab, m) {
  m.doc() = "gaitlab's C++ core (pybind11); use the pure-Python package gaitlab on top of it.";
  m.attr("__version__") = GAITLAB_PYTHON_VERSION;
  gaitlab::python::init_models(m);
  gaitlab::python::init_walker_models(m);
  gaitlab::python::init_control(m);
  gaitlab::python::init_hopper(m);
  gaitlab::python::init_walkers(m);
  gaitlab::python::init_toddler(m);
  gaitlab::python::init_python_model(m);
  gaitlab::python::init_viz(m);
}
