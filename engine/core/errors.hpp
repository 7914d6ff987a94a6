#pragma once
// Errors that reach a user, and the debug-only assertion for our own invariants.
//
// InputError names the field of the case document (dotted path, e.g. "structure.mu") that is to
// blame; the server turns it into {"status": 422, "message": ..., "field": ...}, the CLI into a JSON
// error on stderr with exit code 2. Everything else the engine throws is a bug or a numerical failure.
#include <cassert>
#include <stdexcept>
#include <string>
#include <vector>

namespace flutterlab {

struct InputError {
  std::string field;    // dotted path into the case document; empty when no single field is to blame
  std::string message;  // what is wrong and what would be right, for a person
};

/// One or more input errors, thrown by parsing and validation.
class InvalidInput : public std::runtime_error {
 public:
  explicit InvalidInput(std::vector<InputError> errors);
  InvalidInput(std::string field, std::string message);
  const std::vector<InputError>& errors() const { return errors_; }

 private:
  std::vector<InputError> errors_;
};

/// A document that is not well-formed (not JSON, nested too deep, a key twice, a number out of
/// range): the server answers 400 instead of the 422 of a well-formed document with wrong values.
class MalformedDocument : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

/// A run that diverged (NaN, negative density or pressure): says where and when.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a run that saw its cancellation flag set.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace flutterlab

#ifdef NDEBUG
#define FLUTTERLAB_ASSERT(condition) ((void)0)
#else
#define FLUTTERLAB_ASSERT(condition) assert(condition)
#endif
