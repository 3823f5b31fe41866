// Errors Whirl reports to users. An InputError names the file, the line, the key and the rule broken:
//   FILE:LINE: key 'path.to.key': rule broken (got VALUE)
// Exit codes (app/main.cpp, exitCodeOf): 2 for an InputError, 1 for any other failure.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace whirl {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string key, std::string rule, std::string got = {});
    const std::string& file() const { return file_; }
    int line() const { return line_; }  // 1-based; 0 when unknown
    const std::string& key() const { return key_; }
    const std::string& rule() const { return rule_; }

private:
    std::string file_, key_, rule_;
    int line_;
};

// Any other failure a user can act on (unreachable trim, inconsistent options, I/O failure).
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An exception caught where it cannot be reported (a worker thread, a C callback of SUNDIALS), passed on with what
// happened there: an InputError is rethrown as it is (it names the input; exit 2), any other exception as an
// Error "CONTEXT: its message" that carries the original (std::throw_with_nested: the original's class decides the
// exit code and whether it is an internal error, see exitCodeOf / isInternal).
[[noreturn]] void rethrowWithContext(std::exception_ptr original, const std::string& context);

// The exit code of an exception: 2 when it or an exception nested in it is an InputError, 1 otherwise.
int exitCodeOf(const std::exception& e);
// Whether the innermost exception of the chain is neither an InputError nor an Error (a library's exception,
// std::bad_alloc, ...): reported as "internal".
bool isInternal(const std::exception& e);

}  // namespace whirl
