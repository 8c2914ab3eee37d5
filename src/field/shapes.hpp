#pragma once
// The whole shape library in one include.

#include "field/adopt.hpp"
#include "field/axis_frame.hpp"
#include "field/blends.hpp"
#include "field/bounded.hpp"
#include "field/csg.hpp"
#include "field/custom.hpp"
#include "field/offsets.hpp"
#include "field/primitives.hpp"
#include "field/profile_csg.hpp"
#include "field/profiles.hpp"
#include "field/quadrics.hpp"
#include "field/repeats.hpp"
#include "field/shape.hpp"
#include "field/transforms.hpp"
#include "field/warps.hpp"
