// Soles on the floor (issue 15 item 5). The body is fitted to the motion's
// joints, and a mocap skeleton's ankle and toe joints do not say where the
// skin of the sole is: on 16_15 the fitted right toe's mesh went 4.1 cm into
// the floor and 8 of 95 frames dipped below −2 cm. So the fitted body is
// moved up or down, frame by frame, until its planted sole touches y = 0:
//   planted: a foot with heel or toe in contact (motion/contacts.h on the
//     21 joints)
//   e_t = the lowest vertex of the feet that carry the body (the vertices
//     whose largest skinning weight is that side's ankle or foot joint): a
//     foot flat on the floor (heel and toe planted) if one is, else every
//     planted foot; a foot pivoting on its toe joint pitches its mesh's tip
//     below the floor, and following it sank the body 2–4 cm per push-off
//   frames with no planted foot take e linearly interpolated between the
//     nearest planted frames (held before the first and after the last);
//     a motion with no contact at all is left where it is
//   e smoothed over time (the lowest vertex jumps where support passes from
//     foot to foot): the least-squares trade of the planted frames' floor
//     error against the move's acceleration (kSoleSmoothing)
//   the body's translation y −= e_t
// On planted frames the lowest sole vertex is then near y = 0, and in the
// air the body keeps the height its joints give it relative to the
// neighbouring steps.
#pragma once
#include <vector>

#include "body/skinning.h"
#include "motion/joints.h"

namespace strider {

constexpr double kSoleSmoothing = 3;  // λ: weight of the move's acceleration against its floor error

struct SoleVertices {
  std::vector<int> left, right;  // vertex indices of each foot
};
SoleVertices sole_vertices(const BodyModel& body);

// The lowest y of each foot's vertices on `posed`.
std::array<double, 2> lowest_sole(const PosedBody& posed, const SoleVertices& soles);

// Moves each pose's translation so the planted soles rest on y = 0; returns
// the shift per frame (metres, positive: the body went down).
std::vector<double> rest_soles_on_floor(const BodyModel& body, const BodyShape& shape, const JointMotion& motion,
                                        std::vector<BodyPose>& poses);

}  // namespace strider
