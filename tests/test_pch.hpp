#pragma once
// The headers nearly every test program parses, precompiled once (tests/CMakeLists.txt: gazelab_test_pch) and
// reused by each gtest program: gtest, Eigen, nlohmann::json, OpenCV's core and the scenario layer's headers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/scenario.hpp"
