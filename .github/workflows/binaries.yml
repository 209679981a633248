# Multi-platform FMUs: the FMU library for linux64 (against glibc 2.17), win64 and darwin64, each
# built on its own hosted runner, then packaged into every FMU of the default export by
# `robofmu export --binary` and checked by `robofmu validate`.
name: binaries

on:
  push:
    branches: [main]
  workflow_dispatch:

jobs:
  linux64:
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - name: librobofmu.so against glibc 2.17
        run: cp "$(scripts/build-portable)" librobofmu.so
      - uses: actions/upload-artifact@v4
        with: {name: linux64, path: librobofmu.so}

  win64:
    runs-on: windows-2022
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      # The fmi crate's bindgen needs libclang: the runner image ships LLVM.
      - name: robofmu.dll
        shell: bash
        run: |
          export LIBCLANG_PATH="C:/Program Files/LLVM/bin"
          # The C runtime linked in: VCRUNTIME140.dll is no system DLL (validate refuses it).
          RUSTFLAGS="-C target-feature=+crt-static" cargo build --release --lib
      - uses: actions/upload-artifact@v4
        with: {name: win64, path: target/release/robofmu.dll}

  darwin64:
    runs-on: macos-14
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
        with: {targets: x86_64-apple-darwin}
      # FMI 2.0's darwin64 is x86-64: cross-compiled on the arm64 runner (bindgen finds
      # Xcode's libclang).
      - name: librobofmu.dylib
        run: cargo build --release --lib --target x86_64-apple-darwin
      - uses: actions/upload-artifact@v4
        with: {name: darwin64, path: target/x86_64-apple-darwin/release/librobofmu.dylib}

  fmus:
    needs: [linux64, win64, darwin64]
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: actions/download-artifact@v4
        with: {path: libraries}
      - name: Export with the three libraries and validate every FMU
        run: |
          scripts/setup build
          cargo build --release
          target/release/robofmu export --out fmus --library libraries/linux64/librobofmu.so \
            --binary win64=libraries/win64/robofmu.dll --binary darwin64=libraries/darwin64/librobofmu.dylib
          for fmu in fmus/*.fmu; do target/release/robofmu validate "$fmu"; done
      - uses: actions/upload-artifact@v4
        with: {name: fmus, path: fmus}
