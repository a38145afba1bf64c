#include "core/StopSignals.hpp"

#include <csignal>
#include <signal.h>

namespace spherule {

namespace {

// The one process-wide state of Spherule, and file-local: a POSIX signal handler cannot reach
// an object, so the signal received is kept here (0: none), written only by the handler and
// read through stopRequested() and stopSignal().
volatile std::sig_atomic_t receivedStopSignal = 0;

extern "C" void onStopSignal(int signalNumber)
{
    receivedStopSignal = signalNumber;
    // A second signal terminates at once (sigaction is async-signal-safe).
    struct sigaction defaults {};
    defaults.sa_handler = SIG_DFL;
    sigemptyset(&defaults.sa_mask);
    sigaction(SIGINT, &defaults, nullptr);
    sigaction(SIGTERM, &defaults, nullptr);
}

}  // namespace

void installStopSignalHandlers()
{
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // not SA_RESTART: a blocking read returns and the step finishes
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return receivedStopSignal != 0; }

int stopSignal() { return static_cast<int>(receivedStopSignal); }

}  // namespace spherule
