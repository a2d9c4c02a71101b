#pragma once
// The one exception family of the core for bad input and I/O. Expected numerical outcomes
// (non-convergence, slack droppers) are reported in result objects instead.

#include <stdexcept>
#include <string>

namespace catenary {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Invalid model input. `path()` is the JSON pointer of the offending field ("/sections/0/wires/1/tension_N").
class ModelError : public Error {
public:
    ModelError(std::string path, const std::string& problem)
        : Error((path.empty() ? std::string("/") : path) + ": " + problem), m_path(std::move(path)),
          m_problem(problem) {}
    const std::string& path() const { return m_path; }
    const std::string& problem() const { return m_problem; }

private:
    std::string m_path;
    std::string m_problem;
};

// A file could not be read or written.
class IoError : public Error {
public:
    using Error::Error;
};

} // namespace catenary
