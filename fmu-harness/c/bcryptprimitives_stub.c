/* A stand-in for Windows 10's bcryptprimitives.dll, which Wine 8 lacks and
 * Rust's std imports (ProcessPrng, for HashMap's random keys). The platform
 * test puts it beside its test program only; an FMU never carries it. It
 * answers with advapi32's RtlGenRandom (exported as SystemFunction036). */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
