#include "scenarios/trial_record.hpp"

namespace msh::scenarios {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kLandedEarly:
      return "landed_early";
    case Outcome::kRefused:
      return "refused";
    case Outcome::kEmergencyLanded:
      return "emergency_landed";
    case Outcome::kCrash:
      return "crash";
    case Outcome::kUnsafeLanding:
      return "unsafe_landing";
    case Outcome::kHung:
      return "hung";
    case Outcome::kInvalid:
      return "invalid";
    case Outcome::kError:
      return "error";
    case Outcome::kLanded:
      return "landed";
    case Outcome::kNotFlown:
      return "not_flown";
  }
  return "error";
}

}  // namespace msh::scenarios
