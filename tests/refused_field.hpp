#pragma once
// The field of the InputError a call throws: the tests of every refusal compare it with the field
// the refusal must name.
#include <string>

#include "solver/errors.hpp"

namespace rocksph {

// "" when the call returns.
template <class Call>
std::string refused_field(Call&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.field;
  }
  return "";
}

}  // namespace rocksph
