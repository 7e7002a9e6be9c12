// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder translation unit until the io discipline lands; delete when real sources exist.
namespace telltale::io { void placeholder() {} }
