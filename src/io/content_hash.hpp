// A 64-bit XXH3 of bytes fed in order (xxHash, Debian's libxxhash-dev,
// header-only): what a record lists for each file published beside it, so
// that a reader can tell the file is the one the record was written with
// (io/result_record.hpp, OutputFile). A check, not a signature.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace gaitlab {

class ContentHash {
 public:
  ContentHash();
  ~ContentHash();
  ContentHash(const ContentHash&) = delete;
  ContentHash& operator=(const ContentHash&) = delete;

  void update(std::string_view bytes);
  std::string hex() const;  // 16 hex digits of the bytes so far

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The same of bytes at once.
std::string content_hash_hex(std::string_view bytes);

}  // namespace gaitlab
