#pragma once
// Progress reporting and cancellation of long core calls. The core never starts threads for a
// user interface; callers pass an observer and a std::stop_token.

#include <string>
#include <string_view>
#include <vector>

namespace catenary {

class ProgressObserver {
public:
    virtual ~ProgressObserver() = default;
    // stage: "statics", "dynamics", ...; fraction in [0, 1]; simulatedSeconds for dynamics.
    virtual void progress(std::string_view stage, double fraction, double simulatedSeconds) = 0;

    // Partial results of a dynamic run, offered at display rate (about 20 times a second of wall
    // time) when wantsPartialContact() says so; the run copies nothing for observers that do not.
    struct PartialContact {
        struct Pantograph {
            std::string name;
            std::vector<double> time, position, force; // s, m, N: the step-rate layers new since the last call
        };
        std::vector<Pantograph> pantographs; // train order
    };
    virtual bool wantsPartialContact() const { return false; }
    virtual void partialContact(const PartialContact& /*partial*/) {}
};

class Cancelled : public std::exception {
public:
    const char* what() const noexcept override { return "cancelled"; }
};

} // namespace catenary
