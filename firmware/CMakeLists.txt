# ssl-station robot firmware. Two ways in:
#
#  * its own project, cross-compiled for the MCU (the QEMU-bootable image):
#      cmake -S firmware -B build-mcu -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/arm-none-eabi.cmake
#  * add_subdirectory(firmware) from the station: host libraries
#      ssl_fw_protocol (INTERFACE, header-only wire format)
#      ssl_fw_core     (control code: Hall, speed loop, mixing, failsafe, radio)
#      ssl_fw_host     (ports/host: simulated wheel plant, HostWheel, HostRobot)
#    and, if arm-none-eabi-gcc and qemu-system-arm are installed, the MCU image
#    through ExternalProject (target ssl_fw_mps2_image): SSL_FW_MPS2_ELF,
#    SSL_FW_STM32F405_ELF (netduinoplus2 under QEMU) and ssl_fw_stm32f405_robot.elf
#  * ssl_fw_stm32_drivers: the STM32F405 drivers built for the host, for the
#    register-level tests (tests/firmware/stm32/)
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    project(ssl-firmware VERSION 0.1.0 LANGUAGES C CXX)
    set(CMAKE_CXX_STANDARD 17)
    set(CMAKE_CXX_STANDARD_REQUIRED ON)
    set(CMAKE_CXX_EXTENSIONS OFF)
    if(NOT CMAKE_BUILD_TYPE)
        set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
    endif()
    set(SSL_FW_STANDALONE ON)
else()
    set(SSL_FW_STANDALONE OFF)
endif()

if(DEFINED SSL_WARNINGS)
    set(SSL_FW_WARNINGS ${SSL_WARNINGS})
else()
    set(SSL_FW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
                        -Wno-sign-conversion -Werror)
endif()
# The firmware subset of C++: no exceptions, no RTTI.
set(SSL_FW_CXX_FLAGS -fno-exceptions -fno-rtti)

set(SSL_FW_CORE_SOURCES
    core/HallSpeedEstimator.cpp
    core/RadioLink.cpp
    core/RobotFirmware.cpp
    core/SpeedController.cpp
    core/StepTest.cpp
    core/WheelMixer.cpp)
# The plant model runs on the host and, on-chip, in the QEMU image.
# STM32F405 drivers: in the MCU images and, for the register-level host
# tests, in ssl_fw_stm32_drivers.
set(SSL_FW_STM32_SOURCES
    ports/stm32f405/AdvancedTimerPwm.cpp
    ports/stm32f405/ClockTree.cpp
    ports/stm32f405/Console.cpp
    ports/stm32f405/CycleCounter.cpp
    ports/stm32f405/ExtiHallCapture.cpp
    ports/stm32f405/Iwdg.cpp
    ports/stm32f405/StmAdc.cpp
    ports/stm32f405/StmUsart.cpp
    ports/stm32f405/TimerKicker.cpp
    ports/stm32f405/TimerTick.cpp)
set(SSL_FW_SIM_SOURCES
    ports/host/SimulatedDrive.cpp
    ports/host/SimulatedPower.cpp
    ports/host/WheelPlant.cpp)

if(CMAKE_CROSSCOMPILING)
    # ---------------------------------------------------------------- MCU image
    set(SSL_FW_ROBOT_ID 0 CACHE STRING "Robot id (0..15) baked into the image")
    set(SSL_FW_TEAM 0 CACHE STRING "Team (0 blue, 1 yellow) baked into the image")
    # One MCU image: sources, linker script; prints flash/RAM after the link.
    function(ssl_fw_image name ld)
        add_executable(${name} ${ARGN})
        # Linked by the C driver: Debian ships no libstdc++ for arm-none-eabi by
        # default, and the firmware uses none of it (startup.cpp supplies the two
        # ABI hooks C++ needs).
        set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${ld}" LINKER_LANGUAGE C)
        # Includes name their module: "firmware/core/…", "firmware/protocol/…", so
        # they cannot collide with the station's own core/ headers.
        target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
        target_compile_definitions(${name} PRIVATE
            SSL_FW_ROBOT_ID=${SSL_FW_ROBOT_ID} SSL_FW_TEAM=${SSL_FW_TEAM})
        target_compile_options(${name} PRIVATE ${SSL_FW_WARNINGS} -Wdouble-promotion)
        # No heap: any use of malloc & co. fails the link ("undefined __wrap_malloc").
        target_link_options(${name} PRIVATE
            -T${ld} -L${CMAKE_CURRENT_SOURCE_DIR}/ports/stm32f405
            -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=_malloc_r,--wrap=_free_r
            -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map
            -Wl,--print-memory-usage)
        target_link_libraries(${name} PRIVATE m)
        add_custom_command(TARGET ${name} POST_BUILD
            COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.bin
            COMMAND ${CMAKE_COMMAND} -E echo "${name} flash = text + data, RAM = data + bss (incl. 8 KiB stack):"
            COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
            VERBATIM)
    endfunction()

    ssl_fw_image(ssl_fw_mps2 "${CMAKE_CURRENT_SOURCE_DIR}/ports/mps2-an386/mps2-an386.ld"
        ${SSL_FW_CORE_SOURCES}
        ${SSL_FW_SIM_SOURCES}
        ports/mps2-an386/CmsdkUart.cpp
        ports/mps2-an386/CmsdkWatchdog.cpp
        ports/mps2-an386/SysTickSource.cpp
        ports/mps2-an386/main.cpp
        ports/mps2-an386/startup.cpp)

    # STM32F405: the QEMU board (netduinoplus2, simulated drive on-chip) and a
    # robot board (real PWM, Hall, DMA receive). Same sources, another header.
    set(stm32_ld "${CMAKE_CURRENT_SOURCE_DIR}/ports/stm32f405/stm32f405.ld")
    set(stm32_qemu_ld "${CMAKE_CURRENT_SOURCE_DIR}/ports/stm32f405/stm32f405-qemu.ld")
    ssl_fw_image(ssl_fw_stm32f405 "${stm32_qemu_ld}"
        ${SSL_FW_CORE_SOURCES} ${SSL_FW_SIM_SOURCES} ${SSL_FW_STM32_SOURCES}
        ports/stm32f405/main.cpp ports/stm32f405/startup.cpp)
    target_compile_definitions(ssl_fw_stm32f405 PRIVATE SSL_FW_SIMULATED_DRIVE
        SSL_FW_STM32_BOARD="firmware/ports/stm32f405/boards/Netduinoplus2Qemu.h")
    ssl_fw_image(ssl_fw_stm32f405_robot "${stm32_ld}"
        ${SSL_FW_CORE_SOURCES} ${SSL_FW_STM32_SOURCES}
        ports/stm32f405/main.cpp ports/stm32f405/startup.cpp)
    target_compile_definitions(ssl_fw_stm32f405_robot PRIVATE
        SSL_FW_STM32_BOARD="firmware/ports/stm32f405/boards/SslRobotF405.h")
    return()
endif()

# -------------------------------------------------------------- host libraries
add_library(ssl_fw_protocol INTERFACE)
# Includes name their module ("firmware/core/RobotGeometry.h"), so the
# station's engine/core and the firmware's core cannot shadow each other.
target_include_directories(ssl_fw_protocol INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(ssl_fw_protocol INTERFACE cxx_std_17)

add_library(ssl_fw_core STATIC ${SSL_FW_CORE_SOURCES})
target_link_libraries(ssl_fw_core PUBLIC ssl_fw_protocol)
target_compile_options(ssl_fw_core PRIVATE ${SSL_FW_WARNINGS} ${SSL_FW_CXX_FLAGS})
set_target_properties(ssl_fw_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ssl_fw_host STATIC
    ${SSL_FW_SIM_SOURCES}
    ports/host/HostRobot.cpp
    ports/host/HostWheel.cpp)
target_link_libraries(ssl_fw_host PUBLIC ssl_fw_core)
target_compile_options(ssl_fw_host PRIVATE ${SSL_FW_WARNINGS} ${SSL_FW_CXX_FLAGS})
set_target_properties(ssl_fw_host PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The STM32F405 drivers on the host, pointed at register blocks in RAM by tests.
add_library(ssl_fw_stm32_drivers STATIC ${SSL_FW_STM32_SOURCES})
target_link_libraries(ssl_fw_stm32_drivers PUBLIC ssl_fw_protocol)
target_compile_options(ssl_fw_stm32_drivers PRIVATE ${SSL_FW_WARNINGS} ${SSL_FW_CXX_FLAGS})

if(SSL_FW_STANDALONE)
    return()
endif()

# ------------------------------------------- MCU image from the station build
find_program(SSL_ARM_GCC arm-none-eabi-gcc)
find_program(SSL_QEMU_ARM qemu-system-arm)
set(SSL_FW_MPS2_ELF "" PARENT_SCOPE)
set(SSL_FW_STM32F405_ELF "" PARENT_SCOPE)
if(SSL_ARM_GCC AND SSL_QEMU_ARM)
    include(ExternalProject)
    set(mcu_dir "${CMAKE_BINARY_DIR}/firmware-mps2")
    ExternalProject_Add(ssl_fw_mps2_image
        SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
        BINARY_DIR "${mcu_dir}"
        PREFIX "${CMAKE_BINARY_DIR}/firmware-mps2-ep"
        CMAKE_ARGS
            -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
            -DCMAKE_BUILD_TYPE=MinSizeRel
            -DSSL_FW_ROBOT_ID=3
        BUILD_ALWAYS ON
        INSTALL_COMMAND ""
        BUILD_BYPRODUCTS "${mcu_dir}/ssl_fw_mps2.elf" "${mcu_dir}/ssl_fw_stm32f405.elf"
                         "${mcu_dir}/ssl_fw_stm32f405_robot.elf"
        USES_TERMINAL_BUILD ON)
    set(SSL_FW_MPS2_ELF "${mcu_dir}/ssl_fw_mps2.elf" PARENT_SCOPE)
    set(SSL_FW_STM32F405_ELF "${mcu_dir}/ssl_fw_stm32f405.elf" PARENT_SCOPE)
    set(SSL_QEMU_ARM "${SSL_QEMU_ARM}" PARENT_SCOPE)
    message(STATUS "firmware: MCU images for mps2-an386 and stm32f405 will be built (QEMU tests enabled)")
else()
    message(STATUS "firmware: arm-none-eabi-gcc or qemu-system-arm not found; no MCU image, no QEMU test")
endif()
