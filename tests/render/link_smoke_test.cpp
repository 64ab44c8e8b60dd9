#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

// Proves the windowing and maths dependencies link; glfwInit is avoided because CI has no display.

TEST(LinkSmoke, GlfwReportsVersion3) {
    int major = 0, minor = 0, revision = 0;
    glfwGetVersion(&major, &minor, &revision);
    EXPECT_EQ(major, 3);
    EXPECT_GE(minor, 3);
    EXPECT_NE(glfwGetVersionString(), nullptr);
}

TEST(LinkSmoke, GlmTransformsAPoint) {
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 2.0f, 3.0f));
    const glm::vec4 p = m * glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
    EXPECT_FLOAT_EQ(p.x, 2.0f);
    EXPECT_FLOAT_EQ(p.y, 3.0f);
    EXPECT_FLOAT_EQ(p.z, 4.0f);
    EXPECT_FLOAT_EQ(glm::dot(glm::vec3(1, 0, 0), glm::cross(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1))), 1.0f);
}
