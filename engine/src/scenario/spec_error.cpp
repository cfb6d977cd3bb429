// SpecError's one-line text: the first violation in full, then the pointers of the others.
#include "disph/scenario/scenario.hpp"

namespace disph {

namespace {

std::string one_line(const std::vector<SpecError::Entry>& entries) {
    const auto& first = entries.front();
    std::string text = first.pointer.empty() ? first.message : first.pointer + ": " + first.message;
    if (entries.size() == 1) return text;
    text += " (and " + std::to_string(entries.size() - 1) + " more:";
    for (std::size_t i = 1; i < entries.size(); ++i) text += (i > 1 ? ", " : " ") + entries[i].pointer;
    return text + ")";
}

}  // namespace

SpecError::SpecError(std::vector<Entry> entries) : std::runtime_error(one_line(entries)), entries_(std::move(entries)) {}

}  // namespace disph
