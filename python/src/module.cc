/// gaitlab._gaitlab: the compiled half of the Python package (see python/gaitlab/__init__.py).
#include <pybind11/pybind11.h>

#include "gaitlab/sim/simulate.h"
#include "gaitlab/util/interrupt.h"
#include "module.h"

PYBIND11_MODULE(_gaitlab, m) {
  m.doc() = "gaitlab's C++ core (pybind11); use the pure-Python package gaitlab on top of it.";
  m.attr("__version__") = GAITLAB_PYTHON_VERSION;
  // A computation stopped by a requested interrupt (Ctrl-C, see bind.h: interruptible) is
  // Python's KeyboardInterrupt.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gaitlab::util::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  gaitlab::python::init_models(m);
  gaitlab::python::init_walker_models(m);
  gaitlab::python::init_control(m);
  gaitlab::python::init_hopper(m);
  gaitlab::python::init_walkers(m);
  gaitlab::python::init_toddler(m);
  gaitlab::python::init_python_model(m);
  gaitlab::python::init_viz(m);
}
