// text_table.hpp - an aligned plain-text table: first column left-aligned, the others right-aligned.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace vsh {

class TextTable {
public:
    explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print(std::ostream &out) const;

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

// printf-style formatting of one number, for table cells.
std::string fixed(double value, int decimals);

} // namespace vsh
