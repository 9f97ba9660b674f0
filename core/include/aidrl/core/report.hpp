/// @file report.hpp
/// Experiment reports (being written).
#pragma once
