// Translation unit that owns the shared precompiled torch header (see torch_pch.cmake).
