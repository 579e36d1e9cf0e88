// windborne Python module: Ctrl-C during a computation that runs without the global lock.
#ifndef WINDBORNE_PYTHON_PYTHON_SIGNALS_H
#define WINDBORNE_PYTHON_PYTHON_SIGNALS_H

namespace wb::python {

// Thrown out of a computation when Python has a signal to deliver (KeyboardInterrupt set); the
// binding rethrows it as the Python exception once it holds the lock again
// (pybind11::error_already_set).
struct PythonSignal {};

// Takes the global lock and runs Python's signal handlers (PyErr_CheckSignals): true if one set
// an exception (Ctrl-C: KeyboardInterrupt), which then stays pending. Call without the lock, from
// the thread that released it; in threads other than the main one it returns false.
bool pythonSignalPending();

}  // namespace wb::python

#endif
