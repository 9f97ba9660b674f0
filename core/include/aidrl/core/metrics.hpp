/// @file metrics.hpp
/// Control-engineering figures of a closed-loop run (being written).
#pragma once
