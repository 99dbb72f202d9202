#pragma once
// The heavy headers most of the library's files parse (Eigen, OpenCV's core and imgproc, nlohmann::json, yaml-cpp
// and the standard library's common ones), precompiled once (src/CMakeLists.txt: gazelab_pch) and reused by every
// library target and the gazelab program: 2-6 s less per file.
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
