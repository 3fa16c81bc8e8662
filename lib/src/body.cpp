#include "stride/body.hpp"

#include "stride/fields.hpp"

namespace stride {

// One Error per broken row of body_fields (fields.hpp), in the table's order.
std::vector<Error> Body::broken_rules() const {
  std::vector<Error> errors;
  for (const BrokenField<Body>& broken : check_fields<Body>(body_fields, *this)) {
    const std::string name = broken.row->name;
    errors.push_back(
        Error::invalid_argument("body." + name, "body " + name + " " + what_is_wrong(broken, false)));
  }
  return errors;
}

double preferred_step_length(const Body& body) { return body.gait.step_length; }

Status Body::validate() const {
  const std::vector<Error> errors = broken_rules();
  if (errors.empty()) return Ok{};
  Error all = errors.front();
  for (std::size_t i = 1; i < errors.size(); ++i) all.message += "\n" + errors[i].message;
  return all;
}

}  // namespace stride
