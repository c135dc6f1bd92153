#pragma once
// Reading a claims file (YAML; format in docs/reduce.md, the study's in
// campaigns/paper.claims.yaml). Errors take the compilers' form, as the campaign file's do:
//   paper.claims.yaml:41:13: claims[3].statistic.kind: 'slope': expected one of value, ratio, ...

#include <stdexcept>
#include <string>
#include <vector>

#include "reduce/claims/claim.hpp"

namespace orowan::reduce::claims {

class ClaimsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<Claim> read_claims_file(const std::string& path);
// The same from text (`path` only names it in messages); for tests.
std::vector<Claim> parse_claims(const std::string& text, const std::string& path);

}  // namespace orowan::reduce::claims
