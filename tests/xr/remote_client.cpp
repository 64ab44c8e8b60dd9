// polyvox_xr_remote_client — drives Monado's remote driver from an input timeline: connects to
// 127.0.0.1:PORT (retrying until the service listens), then streams the timeline's state at 100 Hz,
// looping it, until killed or --seconds have passed.
//
//   polyvox_xr_remote_client TIMELINE [--port 4242] [--period S] [--seconds S]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

#include "polyvox/input/input_script.h"
#include "remote_packet.h"

namespace {

int connect_with_retry(int port, double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        const int fd = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
            const int one = 1;
            setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            return fd;
        }
        close(fd);
        if (std::chrono::steady_clock::now() > until) return -1;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

bool read_full(int fd, void* data, size_t n) {
    auto* p = static_cast<uint8_t*>(data);
    while (n > 0) {
        const ssize_t got = read(fd, p, n);
        if (got <= 0) return false;
        p += got;
        n -= static_cast<size_t>(got);
    }
    return true;
}

bool write_full(int fd, const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    while (n > 0) {
        const ssize_t put = send(fd, p, n, MSG_NOSIGNAL);
        if (put <= 0) return false;
        p += put;
        n -= static_cast<size_t>(put);
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: polyvox_xr_remote_client TIMELINE [--port 4242] [--period S] [--seconds S]\n";
        return 2;
    }
    int port = 4242;
    double period = 0.0, seconds = 0.0;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string opt = argv[i];
        if (opt == "--port")
            port = std::atoi(argv[i + 1]);
        else if (opt == "--period")
            period = std::atof(argv[i + 1]);
        else if (opt == "--seconds")
            seconds = std::atof(argv[i + 1]);
        else {
            std::cerr << "polyvox_xr_remote_client: unknown option " << opt << '\n';
            return 2;
        }
    }
    try {
        const pv::input::InputTimeline timeline = pv::input::InputTimeline::load(argv[1]);
        if (period <= 0.0) period = timeline.duration() + 1.0;
        const int fd = connect_with_retry(port, 30.0);
        if (fd < 0) {
            std::cerr << "polyvox_xr_remote_client: nothing listens on 127.0.0.1:" << port
                      << " (is monado-service up with "
                      << "P_OVERRIDE_ACTIVE_CONFIG=remote?)\n";
            return 1;
        }
        // The service opens with its current state; it is the template (field of view and all).
        pv::xr::remote::Packet base{};
        if (!read_full(fd, &base, sizeof base)) {
            std::cerr
                << "polyvox_xr_remote_client: the service closed the connection before sending its state\n";
            return 1;
        }
        std::cout << "connected to 127.0.0.1:" << port << "; streaming " << argv[1] << " every " << period
                  << " s" << std::endl;
        const auto t0 = std::chrono::steady_clock::now();
        auto next = t0;
        uint64_t sent = 0;
        for (;;) {
            const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (seconds > 0.0 && t > seconds) break;
            const pv::xr::remote::Packet packet =
                pv::xr::remote::packet_for(timeline.sample(std::fmod(t, period)), base);
            if (!write_full(fd, &packet, sizeof packet)) {
                std::cout << "the service closed the connection after " << sent << " packets" << std::endl;
                break;
            }
            ++sent;
            next += std::chrono::milliseconds(10);
            std::this_thread::sleep_until(next);
        }
        close(fd);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "polyvox_xr_remote_client: " << e.what() << '\n';
        return 1;
    }
}
