#pragma once
/// The parts of the compiled module gaitlab._gaitlab, one function per source file.
#include <pybind11/pybind11.h>

namespace gaitlab::python {

void init_models(pybind11::module_& m);         // models.cc: the plants
void init_walker_models(pybind11::module_& m);  // walker_models.cc: the walkers and their maps
void init_control(pybind11::module_& m);        // control.cc: LQR, value iteration, return-map fits
void init_hopper(pybind11::module_& m);         // hopper.cc: HopperTask and the Hopper-v0 core
void init_walkers(pybind11::module_& m);        // walkers.cc: the compass gait with hip torque
void init_toddler(pybind11::module_& m);        // toddler.cc: Toddler-v0 and ToddlerStride-v0 cores
void init_python_model(pybind11::module_& m);   // python_model.cc: models written in Python
void init_viz(pybind11::module_& m);            // viz.cc: the walker viewer's page

}  // namespace gaitlab::python
