/* bcryptprimitives.dll's ProcessPrng, which Windows 10 and newer provide and Rust's standard library imports for its
 * random seeds. Debian 12's wine (8.0) lacks the DLL, so the wine test puts this stub beside its master, over
 * RtlGenRandom (advapi32's SystemFunction036). Test environment only: the FMU's DLL is unchanged. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
  while (length > 0) {
    ULONG n = length > 0x10000000 ? 0x10000000 : (ULONG)length;
    if (!SystemFunction036(data, n)) return FALSE;
    data += n;
    length -= n;
  }
  return TRUE;
}
