#pragma once

namespace ssl {

// Which half of the field our goal is on (SSL-Vision coordinates). The
// referee says it (blue_team_on_positive_half); before it does, the
// scenario or the configuration.
enum class FieldSide { Negative, Positive };

inline FieldSide otherSide(FieldSide s)
{
    return s == FieldSide::Negative ? FieldSide::Positive : FieldSide::Negative;
}

} // namespace ssl
