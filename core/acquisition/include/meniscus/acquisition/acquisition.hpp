#pragma once
// Everything the acquisition library offers, for callers that want one include.
#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/channel.hpp"
#include "meniscus/acquisition/column_mapping.hpp"
#include "meniscus/acquisition/follower.hpp"
#include "meniscus/acquisition/model.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "meniscus/acquisition/units.hpp"
