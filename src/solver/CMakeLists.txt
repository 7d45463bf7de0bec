add_library(unjam_solver nlgs.cpp anderson.cpp contact_packet.cpp contact_slip.cpp moreau_jean.cpp)
target_include_directories(unjam_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_solver PUBLIC unjam_contacts)
# The four-lane packet kernel in its own translation unit built for AVX (never FMA: the bits must
# not depend on the width). It is called only on processors that have AVX.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(unjam_solver PRIVATE contact_packet_avx.cpp)
  set_source_files_properties(contact_packet_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx;-mno-fma")
  target_compile_definitions(unjam_solver PRIVATE UNJAM_AVX_KERNEL)
endif()
