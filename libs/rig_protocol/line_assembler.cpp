/**
 * @file line_assembler.cpp
 * Line reassembly with a length limit.
 */
#include "line_assembler.hpp"

namespace aidrl::serial_rig {

void LineAssembler::feed(std::string_view bytes) {
  for (const char ch : bytes) {
    if (ch == '\n') {
      if (!skipping_) lines_.push_back(std::move(partial_));
      partial_.clear();
      skipping_ = false;
      continue;
    }
    if (skipping_) continue;
    if (partial_.size() >= max_line_) {
      partial_.clear();
      skipping_ = true;
      ++overlong_;
      continue;
    }
    partial_ += ch;
  }
}

bool LineAssembler::next(std::string &line) {
  if (lines_.empty()) return false;
  line = std::move(lines_.front());
  lines_.pop_front();
  return true;
}

void LineAssembler::clear() noexcept {
  lines_.clear();
  partial_.clear();
  skipping_ = false;
}

std::size_t LineAssembler::pending_bytes() const noexcept {
  std::size_t n = partial_.size();
  for (const std::string &l : lines_) n += l.size() + 1;
  return n;
}

}  // namespace aidrl::serial_rig
