// vtuRewrite IN OUT: reads a .vtu with readVtu and writes it back with writeVtu's binary
// encoding, the one the solver writes. test_vtu_meshio.py uses it to write the particle
// state of tests/validation/data/offsetCollision.vtu (a raw appended file meshio misreads)
// as the current writer would.
#include <iostream>

#include "core/Error.hpp"
#include "io/VtkIO.hpp"

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: vtuRewrite IN OUT\n";
        return 1;
    }
    try {
        spherule::writeVtu(spherule::readVtu(argv[1]), argv[2]);
    } catch (const spherule::Error& e) {
        std::cerr << e.what() << '\n';
        return 1;
    }
    return 0;
}
