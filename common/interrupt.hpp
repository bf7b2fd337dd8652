#pragma once
// SIGINT/SIGTERM set a flag; long loops poll interrupted() at safe points (between events,
// between steps), write what they have (a checkpoint, a closed *.partial file) and stop
// with a RunError whose message says where the data is.
#include <atomic>

namespace lf {

void install_interrupt_handlers();  // called once by main()
bool interrupted();
void clear_interrupt();  // tests
int interrupt_signal();  // the signal number received, or 0

}  // namespace lf
