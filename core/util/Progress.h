#pragma once
// Progress reporting and cancellation of long core calls. The core never starts threads for a
// user interface; callers pass an observer and a std::stop_token.

#include <string_view>

namespace catenary {

class ProgressObserver {
public:
    virtual ~ProgressObserver() = default;
    // stage: "statics", "dynamics", ...; fraction in [0, 1]; simulatedSeconds for dynamics.
    virtual void progress(std::string_view stage, double fraction, double simulatedSeconds) = 0;
};

class Cancelled : public std::exception {
public:
    const char* what() const noexcept override { return "cancelled"; }
};

} // namespace catenary
