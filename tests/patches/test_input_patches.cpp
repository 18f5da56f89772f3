// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>

int p3;
