#include "viewer/x11_window.h"

#include "viewer/input_queue.h"

// Xlib stays inside this file: its headers define macros (None, Bool, Status, ...) that clash
// with ordinary C++ names.
#include <X11/XKBlib.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>
#include <sys/select.h>

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace uav::viewer {
namespace {

using render::UiKey;

/// One colour channel of a TrueColor visual: where its bits sit in a pixel value.
struct Channel {
  unsigned long mask = 0;
  int shift = 0;     ///< position of the lowest bit
  unsigned max = 0;  ///< largest channel value, e.g. 255 for 8 bits

  explicit Channel(unsigned long m = 0) : mask(m) {
    if (m == 0) return;
    shift = std::countr_zero(m);
    max = static_cast<unsigned>(m >> shift);
  }
  unsigned long encode(std::uint8_t v) const {
    const unsigned long scaled = max == 255 ? v : (static_cast<unsigned long>(v) * max + 127) / 255;
    return scaled << shift;
  }
  std::uint8_t decode(unsigned long pixel) const {
    const unsigned long v = (pixel & mask) >> shift;
    return static_cast<std::uint8_t>(max == 255 ? v : (v * 255 + max / 2) / max);
  }
};

bool hostIsLittleEndian() {
  return std::endian::native == std::endian::little;
}

/// X errors during a read-back are recorded here instead of ending the process (Xlib's
/// default handler exits).
int lastXError = 0;
int recordXError(Display*, XErrorEvent* e) {
  lastXError = e->error_code;
  return 0;
}

std::optional<UiKey> uiKeyFor(KeySym sym) {
  switch (sym) {
    case XK_Tab:
    case XK_ISO_Left_Tab:
      return UiKey::Tab;
    case XK_Left:
    case XK_KP_Left:
      return UiKey::LeftArrow;
    case XK_Right:
    case XK_KP_Right:
      return UiKey::RightArrow;
    case XK_Up:
    case XK_KP_Up:
      return UiKey::UpArrow;
    case XK_Down:
    case XK_KP_Down:
      return UiKey::DownArrow;
    case XK_Page_Up:
    case XK_KP_Page_Up:
      return UiKey::PageUp;
    case XK_Page_Down:
    case XK_KP_Page_Down:
      return UiKey::PageDown;
    case XK_Home:
    case XK_KP_Home:
      return UiKey::Home;
    case XK_End:
    case XK_KP_End:
      return UiKey::End;
    case XK_Insert:
    case XK_KP_Insert:
      return UiKey::Insert;
    case XK_Delete:
    case XK_KP_Delete:
      return UiKey::Delete;
    case XK_BackSpace:
      return UiKey::Backspace;
    case XK_space:
      return UiKey::Space;
    case XK_Return:
      return UiKey::Enter;
    case XK_KP_Enter:
      return UiKey::KeypadEnter;
    case XK_Escape:
      return UiKey::Escape;
    case XK_a:
      return UiKey::A;
    case XK_c:
      return UiKey::C;
    case XK_v:
      return UiKey::V;
    case XK_x:
      return UiKey::X;
    case XK_y:
      return UiKey::Y;
    case XK_z:
      return UiKey::Z;
    default:
      return std::nullopt;
  }
}

/// XLookupString gives Latin-1 bytes; ImGui wants UTF-8. Control characters are dropped.
std::string latin1ToUtf8(const char* bytes, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c < 0x20 || c == 0x7f || (c >= 0x80 && c < 0xa0)) continue;
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back(static_cast<char>(0xc0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
    }
  }
  return out;
}

}  // namespace

struct X11Window::Impl {
  Display* display = nullptr;
  int screen = 0;
  Visual* visual = nullptr;
  int depth = 0;
  Window window = 0;
  GC gc = nullptr;
  Atom wmDelete = 0;
  Channel red, green, blue;
  XImage* image = nullptr;  ///< the last presented frame, for Expose
  std::string name;

  InputQueue input;
  Modifiers mods;  ///< as of the last event

  ~Impl() {
    if (display == nullptr) return;
    if (image != nullptr) XDestroyImage(image);  // frees its pixel buffer too
    if (gc != nullptr) XFreeGC(display, gc);
    if (window != 0) XDestroyWindow(display, window);
    XCloseDisplay(display);
  }

  void modifiersFrom(unsigned int state) {
    mods.ctrl = (state & ControlMask) != 0;
    mods.shift = (state & ShiftMask) != 0;
    mods.alt = (state & Mod1Mask) != 0;
    mods.super = (state & Mod4Mask) != 0;
  }

  /// The event's state is from before the event: a modifier key's own press or release
  /// changes it. Returns whether `sym` is a modifier key.
  bool modifierKey(KeySym sym, bool down) {
    switch (sym) {
      case XK_Control_L:
      case XK_Control_R:
        mods.ctrl = down;
        return true;
      case XK_Shift_L:
      case XK_Shift_R:
        mods.shift = down;
        return true;
      case XK_Alt_L:
      case XK_Alt_R:
      case XK_Meta_L:
      case XK_Meta_R:
        mods.alt = down;
        return true;
      case XK_Super_L:
      case XK_Super_R:
        mods.super = down;
        return true;
      default:
        return false;
    }
  }

  void push(InputEvent::Kind kind, float x = 0.0f, float y = 0.0f) {
    InputEvent e;
    e.kind = kind;
    e.x = x;
    e.y = y;
    e.mods = mods;
    input.push(std::move(e));
  }

  /// Converts RGB8 into the visual's pixel format, into `image` (re-made when the size changes).
  void fill(const render::Image& rgb) {
    if (image == nullptr || image->width != rgb.width || image->height != rgb.height) {
      if (image != nullptr) XDestroyImage(image);
      image =
          XCreateImage(display, visual, static_cast<unsigned>(depth), ZPixmap, 0, nullptr,
                       static_cast<unsigned>(rgb.width), static_cast<unsigned>(rgb.height), 32, 0);
      if (image == nullptr) throw X11Error("XCreateImage failed for the default visual");
      image->data =
          static_cast<char*>(std::malloc(static_cast<size_t>(image->bytes_per_line) * rgb.height));
      if (image->data == nullptr) {
        XDestroyImage(image);
        image = nullptr;
        throw X11Error("out of memory for a " + std::to_string(rgb.width) + "x" +
                       std::to_string(rgb.height) + " XImage");
      }
    }
    const bool native32 =
        image->bits_per_pixel == 32 && (image->byte_order == LSBFirst) == hostIsLittleEndian();
    for (int y = 0; y < rgb.height; ++y) {
      const std::uint8_t* src = rgb.pixel(0, y);
      if (native32) {
        auto* row = reinterpret_cast<std::uint32_t*>(image->data + static_cast<size_t>(y) *
                                                                       image->bytes_per_line);
        for (int x = 0; x < rgb.width; ++x, src += 3) {
          row[x] = static_cast<std::uint32_t>(red.encode(src[0]) | green.encode(src[1]) |
                                              blue.encode(src[2]));
        }
      } else {
        for (int x = 0; x < rgb.width; ++x, src += 3) {
          XPutPixel(image, x, y, red.encode(src[0]) | green.encode(src[1]) | blue.encode(src[2]));
        }
      }
    }
  }

  void put() {
    if (image == nullptr) return;
    XPutImage(display, window, gc, image, 0, 0, 0, 0, static_cast<unsigned>(image->width),
              static_cast<unsigned>(image->height));
  }
};

X11Window::X11Window(const std::string& title, int width, int height, const std::string& display)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  Impl& x = *impl_;
  const char* env = std::getenv("DISPLAY");
  if (display.empty() && (env == nullptr || *env == '\0')) {
    throw NoDisplayError("DISPLAY is not set");
  }
  x.name = display.empty() ? env : display;
  x.display = XOpenDisplay(x.name.c_str());
  if (x.display == nullptr) throw NoDisplayError("cannot open display \"" + x.name + "\"");
  x.screen = DefaultScreen(x.display);
  x.visual = DefaultVisual(x.display, x.screen);
  x.depth = DefaultDepth(x.display, x.screen);
  XVisualInfo templ{};
  templ.visualid = XVisualIDFromVisual(x.visual);
  int count = 0;
  XVisualInfo* info = XGetVisualInfo(x.display, VisualIDMask, &templ, &count);
  const bool trueColor = info != nullptr && count > 0 && info->c_class == TrueColor;
  if (info != nullptr) XFree(info);
  if (!trueColor) {
    throw X11Error("display \"" + x.name + "\": the default visual is not TrueColor (depth " +
                   std::to_string(x.depth) +
                   "); start the server with a 24-bit screen, e.g. "
                   "Xvfb :99 -screen 0 1280x1024x24");
  }
  x.red = Channel(x.visual->red_mask);
  x.green = Channel(x.visual->green_mask);
  x.blue = Channel(x.visual->blue_mask);

  const Window root = RootWindow(x.display, x.screen);
  XSetWindowAttributes attributes{};
  attributes.background_pixel = WhitePixel(x.display, x.screen);
  attributes.border_pixel = BlackPixel(x.display, x.screen);
  attributes.event_mask = ExposureMask | StructureNotifyMask | KeyPressMask | KeyReleaseMask |
                          ButtonPressMask | ButtonReleaseMask | PointerMotionMask |
                          EnterWindowMask | LeaveWindowMask | FocusChangeMask;
  x.window = XCreateWindow(x.display, root, 0, 0, static_cast<unsigned>(width),
                           static_cast<unsigned>(height), 0, x.depth, InputOutput, x.visual,
                           CWBackPixel | CWBorderPixel | CWEventMask, &attributes);
  XStoreName(x.display, x.window, title.c_str());
  XClassHint classHint{};
  std::string resName = "uavsim", resClass = "Uavsim";
  classHint.res_name = resName.data();
  classHint.res_class = resClass.data();
  XSetClassHint(x.display, x.window, &classHint);
  XSizeHints* hints = XAllocSizeHints();
  hints->flags = PMinSize | PPosition | PSize;
  hints->min_width = 64;
  hints->min_height = 64;
  hints->x = 0;
  hints->y = 0;
  hints->width = width;
  hints->height = height;
  XSetWMNormalHints(x.display, x.window, hints);
  XFree(hints);
  x.wmDelete = XInternAtom(x.display, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(x.display, x.window, &x.wmDelete, 1);
  // Held keys send one release, at the end, instead of a release/press pair per repeat.
  XkbSetDetectableAutoRepeat(x.display, True, nullptr);
  x.gc = XCreateGC(x.display, x.window, 0, nullptr);
  XMapWindow(x.display, x.window);

  // Wait until it is shown: drawing into an unmapped window is lost.
  XEvent event;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    if (XCheckTypedWindowEvent(x.display, x.window, MapNotify, &event)) break;
    if (std::chrono::steady_clock::now() > deadline) {
      throw X11Error("display \"" + x.name + "\": the window was not mapped within 10 s");
    }
    waitForEvents(0.05);
  }
}

X11Window::~X11Window() = default;

std::string X11Window::displayName() const {
  return impl_->name;
}

int X11Window::bitsPerChannel() const {
  return std::bit_width(std::min({impl_->red.max, impl_->green.max, impl_->blue.max}));
}

void X11Window::waitForEvents(double timeoutSeconds) {
  Display* d = impl_->display;
  if (XPending(d) > 0) return;
  const int fd = ConnectionNumber(d);
  fd_set set;
  FD_ZERO(&set);
  FD_SET(fd, &set);
  const double t = std::max(0.0, timeoutSeconds);
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(t);
  tv.tv_usec = static_cast<suseconds_t>((t - static_cast<double>(tv.tv_sec)) * 1e6);
  select(fd + 1, &set, nullptr, nullptr, &tv);
}

void X11Window::pollEvents() {
  Impl& x = *impl_;
  while (XPending(x.display) > 0) {
    XEvent e;
    XNextEvent(x.display, &e);
    hadEvents_ = true;
    switch (e.type) {
      case Expose:
        if (e.xexpose.count == 0) {
          x.put();
          XFlush(x.display);
        }
        break;
      case ConfigureNotify:
        width_ = e.xconfigure.width;
        height_ = e.xconfigure.height;
        break;
      case ClientMessage:
        if (static_cast<Atom>(e.xclient.data.l[0]) == x.wmDelete) closeRequested_ = true;
        break;
      case MotionNotify:
        x.modifiersFrom(e.xmotion.state);
        x.push(InputEvent::Kind::Pointer, static_cast<float>(e.xmotion.x),
               static_cast<float>(e.xmotion.y));
        break;
      case EnterNotify:
        x.push(InputEvent::Kind::Pointer, static_cast<float>(e.xcrossing.x),
               static_cast<float>(e.xcrossing.y));
        break;
      case LeaveNotify:
        x.push(InputEvent::Kind::Leave);
        break;
      case ButtonPress:
      case ButtonRelease: {
        const bool down = e.type == ButtonPress;
        x.modifiersFrom(e.xbutton.state);
        InputEvent b;
        b.x = static_cast<float>(e.xbutton.x);
        b.y = static_cast<float>(e.xbutton.y);
        b.down = down;
        b.mods = x.mods;
        switch (e.xbutton.button) {
          case Button1:
            b.kind = InputEvent::Kind::Button;
            b.button = 0;
            break;
          case Button3:
            b.kind = InputEvent::Kind::Button;
            b.button = 1;
            break;
          case Button2:
            b.kind = InputEvent::Kind::Button;
            b.button = 2;
            break;
          case Button4:
            b.kind = InputEvent::Kind::Wheel;
            b.wheel = down ? 1.0f : 0.0f;
            break;
          case Button5:
            b.kind = InputEvent::Kind::Wheel;
            b.wheel = down ? -1.0f : 0.0f;
            break;
          default:
            continue;
        }
        if (b.kind == InputEvent::Kind::Wheel && !down) break;
        x.input.push(std::move(b));
        break;
      }
      case KeyPress:
      case KeyRelease: {
        const bool down = e.type == KeyPress;
        x.modifiersFrom(e.xkey.state);
        char bytes[32];
        KeySym sym = NoSymbol;
        const int n = XLookupString(&e.xkey, bytes, sizeof bytes, &sym, nullptr);
        if (x.modifierKey(sym, down)) {
          x.push(InputEvent::Kind::Modifiers);
          break;
        }
        // Letters by their unshifted symbol, so Ctrl+Shift+Z is still Z.
        std::optional<UiKey> key = uiKeyFor(sym);
        if (!key) key = uiKeyFor(XLookupKeysym(&e.xkey, 0));
        if (key) {
          InputEvent k;
          k.kind = InputEvent::Kind::Key;
          k.key = *key;
          k.down = down;
          k.mods = x.mods;
          x.input.push(std::move(k));
        }
        if (down && !x.mods.ctrl && !x.mods.alt) {
          std::string typed = latin1ToUtf8(bytes, n);
          if (!typed.empty()) {
            InputEvent t;
            t.kind = InputEvent::Kind::Text;
            t.text = std::move(typed);
            t.mods = x.mods;
            x.input.push(std::move(t));
          }
        }
        break;
      }
      case FocusOut:
        x.mods = {};
        x.push(InputEvent::Kind::ReleaseAll);
        break;
      case MappingNotify:
        XRefreshKeyboardMapping(&e.xmapping);
        break;
      default:
        break;
    }
  }
}

void X11Window::present(const render::Image& image) {
  Impl& x = *impl_;
  x.fill(image);
  x.put();
  // White where the image does not reach (a window bigger than the figure).
  if (width_ > image.width) XClearArea(x.display, x.window, image.width, 0, 0, 0, False);
  if (height_ > image.height) XClearArea(x.display, x.window, 0, image.height, 0, 0, False);
  XSync(x.display, False);
}

render::Image X11Window::readBack(int width, int height) const {
  Impl& x = *impl_;
  XSync(x.display, False);
  lastXError = 0;
  auto* previous = XSetErrorHandler(recordXError);
  XImage* got = XGetImage(x.display, x.window, 0, 0, static_cast<unsigned>(width),
                          static_cast<unsigned>(height), AllPlanes, ZPixmap);
  XSync(x.display, False);
  XSetErrorHandler(previous);
  if (got == nullptr || lastXError != 0) {
    if (got != nullptr) XDestroyImage(got);
    throw X11Error("display \"" + x.name + "\": XGetImage of the window's " +
                   std::to_string(width) + "x" + std::to_string(height) + " px failed (X error " +
                   std::to_string(lastXError) + "; is the window fully on screen?)");
  }
  render::Image out = render::Image::filled(width, height, 0, 0, 0);
  for (int yy = 0; yy < height; ++yy) {
    for (int xx = 0; xx < width; ++xx) {
      const unsigned long p = XGetPixel(got, xx, yy);
      std::uint8_t* dst = out.pixel(xx, yy);
      dst[0] = x.red.decode(p);
      dst[1] = x.green.decode(p);
      dst[2] = x.blue.decode(p);
    }
  }
  XDestroyImage(got);
  return out;
}

render::UiInput X11Window::takeInput() {
  hadEvents_ = false;
  return impl_->input.take();
}

bool X11Window::hadEvents() const {
  return hadEvents_ || impl_->input.pending();
}

}  // namespace uav::viewer
