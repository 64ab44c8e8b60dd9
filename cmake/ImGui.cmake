# polyvox_imgui: Debian's prebuilt Dear ImGui (libimgui-dev) plus its GLFW and OpenGL3 backends, which
# Debian ships only as example sources.
#
# The OpenGL3 backend is built against glad (IMGUI_IMPL_OPENGL_LOADER_CUSTOM) instead of its bundled
# gl3w loader: 1.86's loader writes one entry past its proc array (UBSan aborts the asan preset), and it
# dlopens libGL/GLX, while our contexts come from EGL. So ImGui_ImplOpenGL3_Init needs a context made
# current and glad loaded first, which HeadlessGl (and any GLFW window path calling gladLoadGL) does.

pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

set(POLYVOX_IMGUI_BACKEND_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Where libimgui-dev installs the backend sources")
find_path(POLYVOX_IMGUI_BACKEND_INCLUDE imgui_impl_opengl3.h PATHS ${IMGUI_INCLUDE_DIRS}
          PATH_SUFFIXES backends REQUIRED NO_DEFAULT_PATH)

foreach(_src imgui_impl_glfw.cpp imgui_impl_opengl3.cpp)
  if(NOT EXISTS "${POLYVOX_IMGUI_BACKEND_DIR}/${_src}")
    message(FATAL_ERROR "ImGui backend ${_src} not found in ${POLYVOX_IMGUI_BACKEND_DIR} (libimgui-dev)")
  endif()
endforeach()

add_library(polyvox_imgui STATIC "${POLYVOX_IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp"
                                 "${POLYVOX_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp")
target_include_directories(polyvox_imgui SYSTEM PUBLIC "${POLYVOX_IMGUI_BACKEND_INCLUDE}")
target_link_libraries(polyvox_imgui PUBLIC PkgConfig::IMGUI glfw polyvox_glad)
set_source_files_properties("${POLYVOX_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp" PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h")
