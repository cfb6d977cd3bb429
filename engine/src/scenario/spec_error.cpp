// The one-line text of a spec error: the first violation in full, then the pointers of the others.
#include "disph/scenario/scenario.hpp"

#include <stdexcept>

namespace disph {

std::string one_line_summary(const std::vector<SpecError::Entry>& entries) {
    if (entries.empty()) throw std::logic_error("a spec error needs at least one entry");
    const auto& first = entries.front();
    std::string text = first.pointer.empty() ? first.message : first.pointer + ": " + first.message;
    if (entries.size() == 1) return text;
    text += " (and " + std::to_string(entries.size() - 1) + " more:";
    for (std::size_t i = 1; i < entries.size(); ++i) text += (i > 1 ? ", " : " ") + entries[i].pointer;
    return text + ")";
}

SpecError::SpecError(std::vector<Entry> entries)
    : std::runtime_error(one_line_summary(entries)), entries_(std::move(entries)) {}

}  // namespace disph
