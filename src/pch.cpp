// The object file that carries src/pch.hpp precompiled (src/CMakeLists.txt: gazelab_pch).
