#version 450 core
// broken.frag — does not compile on purpose (tests/render/shader_error_test.cpp).
layout(location = 0) out vec4 o_colour;
void main() {
    o_colour = vec4(undeclared_variable, 1.0);
}
