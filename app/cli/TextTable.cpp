#include "cli/TextTable.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace variplan::cli {

TextTable::TextTable(std::vector<std::string> header) { rows_.push_back(std::move(header)); }

void TextTable::addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

std::string TextTable::render() const
{
    std::vector<std::size_t> width;
    for (const auto& r : rows_)
        for (std::size_t c = 0; c < r.size(); ++c) {
            if (width.size() <= c) width.push_back(0);
            width[c] = std::max(width[c], r[c].size());
        }
    std::string out;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        for (std::size_t c = 0; c < rows_[i].size(); ++c) {
            out += c ? "  " : "";
            out += std::string(width[c] - rows_[i][c].size(), ' ') + rows_[i][c];
        }
        out += '\n';
        if (i == 0) {
            std::size_t total = 0;
            for (auto w : width) total += w + 2;
            out += std::string(total > 2 ? total - 2 : 0, '-') + '\n';
        }
    }
    return out;
}

}  // namespace variplan::cli
