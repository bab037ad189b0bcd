#pragma once
// Library logging (spdlog) forwarded to Python's `logging` module, logger "scoretrack".
namespace scoretrack::python {

// Makes the forwarding logger spdlog's default. Called once at import.
void install_log_forwarding();

// Sets spdlog's level from the Python logger's effective level, so that messages Python would drop are
// not even formatted. Called (with the GIL) at the start of every entry point.
void sync_log_level();

}  // namespace scoretrack::python
