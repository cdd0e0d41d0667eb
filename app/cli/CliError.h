#pragma once
// A usage or input error: printed as "variplan-cli: <message>" with exit status 2.

#include <stdexcept>

namespace variplan::cli {

class CliError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace variplan::cli
