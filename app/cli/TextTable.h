#pragma once
// Right-aligned plain-text table for terminal reports.

#include "io/TextFormat.h"

#include <string>
#include <vector>

namespace variplan::cli {

class TextTable {
public:
    explicit TextTable(std::vector<std::string> header);
    void addRow(std::vector<std::string> row);
    std::string render() const;

private:
    std::vector<std::vector<std::string>> rows_;
};

using variplan::format;  // printf-style formatting (core/io/TextFormat.h)

}  // namespace variplan::cli
