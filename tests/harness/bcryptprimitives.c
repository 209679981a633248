/* ProcessPrng, the one function of Windows 10's bcryptprimitives.dll that Rust's std imports (for
 * HashMap's random keys), for Wine before 9.0, which lacks the DLL: placed beside the harness, it
 * answers from RtlGenRandom (advapi32's SystemFunction036) instead. Windows 10 and newer have the
 * real one; robofmu.dll is the same either way. */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!RtlGenRandom(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
