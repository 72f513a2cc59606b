// A process-wide "stop requested" flag set by SIGINT and SIGTERM, so long runs and
// blocking socket waits can end cleanly and write what they have.
#ifndef AMLOC_ENGINE_NET_INTERRUPT_H_
#define AMLOC_ENGINE_NET_INTERRUPT_H_

namespace amloc {

// Installs handlers for SIGINT and SIGTERM that set the flag (without SA_RESTART,
// so a blocking poll() returns with EINTR). A second signal ends the process.
void InstallInterruptHandler();

// Returns whether SIGINT or SIGTERM arrived since InstallInterruptHandler.
bool InterruptRequested();

// Sets or clears the flag (for tests).
void SetInterruptRequested(bool requested);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NET_INTERRUPT_H_
