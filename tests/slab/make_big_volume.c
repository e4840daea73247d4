/* make_big_volume.c - writes a large raw u16 volume slice by slice (for the slab demo): a ball with a shell, in bounded memory.
 *
 *   make_big_volume NX NY NZ OUT.raw
 *
 * Little-endian u16 samples, x fastest: a dense ball inside a softer shell,
 * centred, with the pattern repeating every 256 slices along z so any slab
 * cuts gradients.  One slice is held at a time. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    unsigned long nx, ny, nz, x, y, z;
    uint8_t *row;
    FILE *f;
    if (argc != 5) {
        fprintf(stderr, "usage: make_big_volume NX NY NZ OUT.raw\n");
        return 2;
    }
    nx = strtoul(argv[1], NULL, 10);
    ny = strtoul(argv[2], NULL, 10);
    nz = strtoul(argv[3], NULL, 10);
    if (nx == 0 || ny == 0 || nz == 0 || nx > 4096 || ny > 4096 || nz > 4096) {
        fprintf(stderr, "make_big_volume: dimensions must be 1 .. 4096\n");
        return 2;
    }
    f = fopen(argv[4], "wb");
    row = malloc(nx * 2);
    if (f == NULL || row == NULL) {
        fprintf(stderr, "make_big_volume: %s: cannot create\n", argv[4]);
        return 1;
    }
    for (z = 0; z < nz; ++z)
        for (y = 0; y < ny; ++y) {
            for (x = 0; x < nx; ++x) {
                const long dx = (long)(2 * x) - (long)nx, dy = (long)(2 * y) - (long)ny;
                const long dz = (long)(2 * (z % 256)) - 256;
                const long d2 = dx * dx * 65536 / (long)(nx * nx) + dy * dy * 65536 / (long)(ny * ny) + dz * dz;
                const unsigned v = d2 < 16000 ? 2400u : d2 < 36000 ? 1100u : 40u;
                row[2 * x] = (uint8_t)(v & 255u);
                row[2 * x + 1] = (uint8_t)(v >> 8);
            }
            if (fwrite(row, 2, nx, f) != nx) {
                fprintf(stderr, "make_big_volume: %s: write failed\n", argv[4]);
                return 1;
            }
        }
    free(row);
    if (fclose(f) != 0) {
        fprintf(stderr, "make_big_volume: %s: write failed\n", argv[4]);
        return 1;
    }
    return 0;
}
