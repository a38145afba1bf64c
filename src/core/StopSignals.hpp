#pragma once
// SIGINT/SIGTERM as a request to stop after the step in progress (CASES.md "system/controlDict":
// the current state is written, then the run exits). Time::advance() turns the request into a
// written last step.
namespace spherule {

// Installs the handlers: a signal sets a flag that stopRequested() reports; each handler is
// reset to the default on the first signal, so a second one terminates at once.
void installStopSignalHandlers();
bool stopRequested();
int stopSignal();  // the signal received, 0 if none

}  // namespace spherule
