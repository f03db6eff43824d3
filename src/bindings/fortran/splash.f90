! Fortran interface to the splash runtime library: a module over the C API (include/splash/splash.h)
! through iso_c_binding, with no name-mangling tricks. Units and conventions are the C API's: Fr =
! V / sqrt(g d) in [0, 1e4]; theta in radians from the horizontal, [1e-6, pi/2]; Co = F_c^max / (m g); Omega a mass
! fraction in [0, 1). Every procedure returns a status (SPLASH_OK = 0 on success); on error,
! splash_error_message() says what was wrong (argument, value, valid range). The library masks
! floating-point traps inside every call, so a host built with -ffpe-trap=invalid,zero,overflow gets a
! status back, never a signal. Documented in docs/hosts/fortran.md.
module splash
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_associated, c_char, c_null_char, c_double, &
                                         c_int32_t, c_int64_t
  implicit none
  private

  ! Status codes (splash.h).
  integer(c_int32_t), parameter, public :: SPLASH_OK = 0, SPLASH_ERROR_INVALID_ARGUMENT = 1, &
                                           SPLASH_ERROR_OUT_OF_RANGE = 2, SPLASH_ERROR_MODEL_FILE = 3, &
                                           SPLASH_ERROR_UNKNOWN_MODEL = 4, SPLASH_ERROR_BUFFER_TOO_SMALL = 5, &
                                           SPLASH_ERROR_INTERNAL = 6
  ! Policies for inputs outside a model's calibrated range.
  integer(c_int32_t), parameter, public :: SPLASH_RANGE_ERROR = 0, SPLASH_RANGE_WARN_ONCE = 1, &
                                           SPLASH_RANGE_EXTRAPOLATE = 2
  ! Regimes of the ejecta law.
  integer(c_int32_t), parameter, public :: SPLASH_REGIME_COHESIONLESS = 0, SPLASH_REGIME_COHESIVE = 1

  !> A model (one parameter set). Open with splash_open, release with splash_close.
  type, public :: splash_model_t
    type(c_ptr) :: handle = c_null_ptr
  end type

  !> A model bound to one bed (Co, Omega): the evaluator of a host's hot loop.
  type, public :: splash_bed_t
    type(c_ptr) :: handle = c_null_ptr
  end type

  !> Mean ejecta of one impact.
  type, public, bind(C) :: splash_ejecta_result_t
    real(c_double) :: n_ej = 0     ! mean number of ejected grains
    real(c_double) :: fr_c = 0     ! threshold Froude number of the bed
    real(c_double) :: n0 = 0       ! slope dN_ej/dFr
    real(c_double) :: fr_star = 0  ! modified Froude number
    integer(c_int32_t) :: regime = 0
    integer(c_int32_t) :: reserved = 0
  end type

  public :: splash_open, splash_close, splash_model_name, splash_rebound, splash_ejecta, splash_ejecta_detail
  public :: splash_bed_open, splash_bed_close, splash_bed_threshold, splash_bed_ejecta, splash_bed_rebound
  public :: splash_froude_number, splash_cohesion_number, splash_error_message, splash_version
  public :: splash_builtin_model_count, splash_builtin_model_name
  public :: splash_size_mismatch  ! for the splash_events module: an array-size error with its message

  !> Rebound means (Eqs. 8-9): one angle, or an array of angles; a bed without bridges (splash_bed_rebound
  !> for a wet bed).
  interface splash_rebound
    module procedure rebound_scalar, rebound_array
  end interface
  !> Mean number of ejecta (Eqs. 10-11, 22-30): one impact, or arrays (each impact with its own bed).
  interface splash_ejecta
    module procedure ejecta_scalar, ejecta_array
  end interface
  !> Mean number of ejecta on one bed: one impact, or arrays.
  interface splash_bed_ejecta
    module procedure bed_ejecta_scalar, bed_ejecta_array
  end interface
  !> Rebound means on one bed (Eqs. 8-9 less the bridges' energy): one impact, or arrays.
  interface splash_bed_rebound
    module procedure bed_rebound_scalar, bed_rebound_array
  end interface

  interface  ! the C API, as declared in splash.h
    function c_version() bind(C, name="splash_version") result(p)
      import :: c_ptr
      type(c_ptr) :: p
    end function
    function c_report_invalid_argument(message) bind(C, name="splash_report_invalid_argument") result(s)
      import :: c_char, c_int32_t
      character(kind=c_char), intent(in) :: message(*)
      integer(c_int32_t) :: s
    end function
    function c_last_error(buf, size, length) bind(C, name="splash_last_error") result(s)
      import :: c_char, c_int32_t
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int32_t), value :: size
      integer(c_int32_t), intent(out) :: length
      integer(c_int32_t) :: s
    end function
    function c_builtin_model_count(count) bind(C, name="splash_builtin_model_count") result(s)
      import :: c_int32_t
      integer(c_int32_t), intent(out) :: count
      integer(c_int32_t) :: s
    end function
    function c_builtin_model_name(index, buf, size, length) bind(C, name="splash_builtin_model_name") result(s)
      import :: c_char, c_int32_t
      integer(c_int32_t), value :: index, size
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int32_t), intent(out) :: length
      integer(c_int32_t) :: s
    end function
    function c_model_open(name, policy, model) bind(C, name="splash_model_open") result(s)
      import :: c_char, c_int32_t, c_ptr
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int32_t), value :: policy
      type(c_ptr), intent(out) :: model
      integer(c_int32_t) :: s
    end function
    function c_model_free(model) bind(C, name="splash_model_free") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: model
      integer(c_int32_t) :: s
    end function
    function c_model_name(model, buf, size, length) bind(C, name="splash_model_name") result(s)
      import :: c_ptr, c_char, c_int32_t
      type(c_ptr), value :: model
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int32_t), value :: size
      integer(c_int32_t), intent(out) :: length
      integer(c_int32_t) :: s
    end function
    function c_rebound_mean(model, theta, e, e_z) bind(C, name="splash_rebound_mean") result(s)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: model
      real(c_double), value :: theta
      real(c_double), intent(out) :: e, e_z
      integer(c_int32_t) :: s
    end function
    function c_rebound_mean_n(model, n, theta, e, e_z) bind(C, name="splash_rebound_mean_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t
      type(c_ptr), value :: model
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: e(*), e_z(*)
      integer(c_int32_t) :: s
    end function
    function c_ejecta_mean(model, fr, theta, co, omega, out) bind(C, name="splash_ejecta_mean") result(s)
      import :: c_ptr, c_double, c_int32_t, splash_ejecta_result_t
      type(c_ptr), value :: model
      real(c_double), value :: fr, theta, co, omega
      type(splash_ejecta_result_t), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    function c_ejecta_mean_n(model, n, fr, theta, co, omega, n_ej) bind(C, name="splash_ejecta_mean_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t
      type(c_ptr), value :: model
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: fr(*), theta(*), co(*), omega(*)
      real(c_double), intent(out) :: n_ej(*)
      integer(c_int32_t) :: s
    end function
    function c_bed_open(model, co, omega, bed) bind(C, name="splash_bed_open") result(s)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: model
      real(c_double), value :: co, omega
      type(c_ptr), intent(out) :: bed
      integer(c_int32_t) :: s
    end function
    function c_bed_free(bed) bind(C, name="splash_bed_free") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: bed
      integer(c_int32_t) :: s
    end function
    function c_bed_threshold(bed, fr_c) bind(C, name="splash_bed_threshold") result(s)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: bed
      real(c_double), intent(out) :: fr_c
      integer(c_int32_t) :: s
    end function
    function c_bed_ejecta_mean(bed, fr, theta, out) bind(C, name="splash_bed_ejecta_mean") result(s)
      import :: c_ptr, c_double, c_int32_t, splash_ejecta_result_t
      type(c_ptr), value :: bed
      real(c_double), value :: fr, theta
      type(splash_ejecta_result_t), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    function c_bed_ejecta_mean_n(bed, n, fr, theta, n_ej) bind(C, name="splash_bed_ejecta_mean_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t
      type(c_ptr), value :: bed
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: fr(*), theta(*)
      real(c_double), intent(out) :: n_ej(*)
      integer(c_int32_t) :: s
    end function
    function c_bed_rebound_mean(bed, fr, theta, e, e_z) bind(C, name="splash_bed_rebound_mean") result(s)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: bed
      real(c_double), value :: fr, theta
      real(c_double), intent(out) :: e, e_z
      integer(c_int32_t) :: s
    end function
    function c_bed_rebound_mean_n(bed, n, fr, theta, e, e_z) bind(C, name="splash_bed_rebound_mean_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t
      type(c_ptr), value :: bed
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: fr(*), theta(*)
      real(c_double), intent(out) :: e(*), e_z(*)
      integer(c_int32_t) :: s
    end function
    function c_froude_number(speed, diameter, gravity, fr) bind(C, name="splash_froude_number") result(s)
      import :: c_double, c_int32_t
      real(c_double), value :: speed, diameter, gravity
      real(c_double), intent(out) :: fr
      integer(c_int32_t) :: s
    end function
    function c_cohesion_number(tension, density, diameter, gravity, co) bind(C, name="splash_cohesion_number") result(s)
      import :: c_double, c_int32_t
      real(c_double), value :: tension, density, diameter, gravity
      real(c_double), intent(out) :: co
      integer(c_int32_t) :: s
    end function
    function c_strlen(p) bind(C, name="strlen") result(n)
      import :: c_ptr, c_int64_t
      type(c_ptr), value :: p
      integer(c_int64_t) :: n
    end function
  end interface

contains

  !> SPLASH_ERROR_INVALID_ARGUMENT, with "PROCEDURE: the arrays ARRAYS must each have N elements, like
  !> fr" as this thread's message (splash_error_message), so that a size error reads like the library's.
  function splash_size_mismatch(procedure_name, arrays, n) result(status)
    character(len=*), intent(in) :: procedure_name, arrays
    integer, intent(in) :: n
    integer(c_int32_t) :: status
    character(len=24) :: count
    write (count, '(i0)') n
    status = c_report_invalid_argument(procedure_name // ": the arrays " // arrays // " must each have " // &
                                       trim(count) // " elements" // c_null_char)
  end function

  !> The first `length` characters of a C buffer as a Fortran string. (The string getters are called
  !> twice, for the length and then the text, each in its own procedure: passing an internal procedure
  !> instead would need a trampoline and an executable stack.)
  function from_c(buf, length) result(text)
    character(kind=c_char), intent(in) :: buf(:)
    integer(c_int32_t), intent(in) :: length
    character(len=:), allocatable :: text
    integer :: i
    allocate (character(len=length) :: text)
    do i = 1, length
      text(i:i) = buf(i)
    end do
  end function

  !> This thread's last error message ("" when the last call succeeded).
  function splash_error_message() result(message)
    character(len=:), allocatable :: message
    character(kind=c_char), allocatable :: buf(:)
    integer(c_int32_t) :: length, needed, status
    allocate (buf(1))
    status = c_last_error(buf, 0_c_int32_t, length)
    deallocate (buf)
    needed = length
    allocate (buf(needed + 1))
    status = c_last_error(buf, needed + 1_c_int32_t, length)
    message = from_c(buf, length)
  end function

  !> The library's version, e.g. "0.1.0".
  function splash_version() result(version)
    character(len=:), allocatable :: version
    character(kind=c_char), pointer :: chars(:)
    type(c_ptr) :: p
    integer :: i, n
    p = c_version()
    n = int(c_strlen(p))
    call c_f_pointer_chars(p, n, chars)
    allocate (character(len=n) :: version)
    do i = 1, n
      version(i:i) = chars(i)
    end do
  end function

  subroutine c_f_pointer_chars(p, n, chars)
    use, intrinsic :: iso_c_binding, only: c_f_pointer
    type(c_ptr), intent(in) :: p
    integer, intent(in) :: n
    character(kind=c_char), pointer, intent(out) :: chars(:)
    call c_f_pointer(p, chars, [n])
  end subroutine

  !> Number of models compiled into the library.
  function splash_builtin_model_count(count) result(status)
    integer, intent(out) :: count
    integer(c_int32_t) :: status, n
    status = c_builtin_model_count(n)
    count = int(n)
  end function

  !> Name of the index-th built-in model, index from 1 to splash_builtin_model_count.
  function splash_builtin_model_name(index, name) result(status)
    integer, intent(in) :: index
    character(len=:), allocatable, intent(out) :: name
    integer(c_int32_t) :: status, length, needed
    character(kind=c_char), allocatable :: buf(:)
    allocate (buf(1))
    status = c_builtin_model_name(int(index - 1, c_int32_t), buf, 0_c_int32_t, length)
    name = ""
    if (status /= SPLASH_OK .and. status /= SPLASH_ERROR_BUFFER_TOO_SMALL) return
    deallocate (buf)
    needed = length
    allocate (buf(needed + 1))
    status = c_builtin_model_name(int(index - 1, c_int32_t), buf, needed + 1_c_int32_t, length)
    if (status == SPLASH_OK) name = from_c(buf, length)
  end function

  !> Opens a model: a built-in name, a path to a model file, or "" for the built-in default.
  !> policy: SPLASH_RANGE_ERROR, SPLASH_RANGE_WARN_ONCE (default) or SPLASH_RANGE_EXTRAPOLATE.
  function splash_open(model, name, policy) result(status)
    type(splash_model_t), intent(out) :: model
    character(len=*), intent(in) :: name
    integer(c_int32_t), intent(in), optional :: policy
    integer(c_int32_t) :: status, p
    p = SPLASH_RANGE_WARN_ONCE
    if (present(policy)) p = policy
    status = c_model_open(trim(name)//c_null_char, p, model%handle)
  end function

  !> Releases a model (a model never opened, or already closed, is fine).
  subroutine splash_close(model)
    type(splash_model_t), intent(inout) :: model
    integer(c_int32_t) :: status
    if (c_associated(model%handle)) status = c_model_free(model%handle)
    model%handle = c_null_ptr
  end subroutine

  !> The model's name.
  function splash_model_name(model) result(name)
    type(splash_model_t), intent(in) :: model
    character(len=:), allocatable :: name
    character(kind=c_char), allocatable :: buf(:)
    integer(c_int32_t) :: length, needed, status
    allocate (buf(1))
    status = c_model_name(model%handle, buf, 0_c_int32_t, length)
    name = ""
    if (status /= SPLASH_OK .and. status /= SPLASH_ERROR_BUFFER_TOO_SMALL) return
    deallocate (buf)
    needed = length
    allocate (buf(needed + 1))
    status = c_model_name(model%handle, buf, needed + 1_c_int32_t, length)
    if (status == SPLASH_OK) name = from_c(buf, length)
  end function

  function rebound_scalar(model, theta, e, e_z) result(status)
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: theta
    real(c_double), intent(out) :: e, e_z
    integer(c_int32_t) :: status
    status = c_rebound_mean(model%handle, theta, e, e_z)
  end function

  function rebound_array(model, theta, e, e_z) result(status)
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: theta(:)
    real(c_double), intent(out) :: e(:), e_z(:)
    integer(c_int32_t) :: status
    if (size(e) /= size(theta) .or. size(e_z) /= size(theta)) then
      status = splash_size_mismatch("splash_rebound", "theta, e, e_z", size(theta))
      return
    end if
    status = c_rebound_mean_n(model%handle, size(theta, kind=c_int64_t), theta, e, e_z)
  end function

  function ejecta_scalar(model, fr, theta, co, omega, n_ej) result(status)
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: fr, theta, co, omega
    real(c_double), intent(out) :: n_ej
    integer(c_int32_t) :: status
    type(splash_ejecta_result_t) :: out
    status = c_ejecta_mean(model%handle, fr, theta, co, omega, out)
    n_ej = out%n_ej
  end function

  function ejecta_array(model, fr, theta, co, omega, n_ej) result(status)
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: fr(:), theta(:), co(:), omega(:)
    real(c_double), intent(out) :: n_ej(:)
    integer(c_int32_t) :: status
    if (any([size(theta), size(co), size(omega), size(n_ej)] /= size(fr))) then
      status = splash_size_mismatch("splash_ejecta", "fr, theta, co, omega, n_ej", size(fr))
      return
    end if
    status = c_ejecta_mean_n(model%handle, size(fr, kind=c_int64_t), fr, theta, co, omega, n_ej)
  end function

  !> The mean ejecta of one impact with the threshold, slope, modified Froude number and regime.
  function splash_ejecta_detail(model, fr, theta, co, omega, result) result(status)
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: fr, theta, co, omega
    type(splash_ejecta_result_t), intent(out) :: result
    integer(c_int32_t) :: status
    status = c_ejecta_mean(model%handle, fr, theta, co, omega, result)
  end function

  !> Binds a model to a bed of cohesion number co and liquid content omega.
  function splash_bed_open(bed, model, co, omega) result(status)
    type(splash_bed_t), intent(out) :: bed
    type(splash_model_t), intent(in) :: model
    real(c_double), intent(in) :: co, omega
    integer(c_int32_t) :: status
    status = c_bed_open(model%handle, co, omega, bed%handle)
  end function

  subroutine splash_bed_close(bed)
    type(splash_bed_t), intent(inout) :: bed
    integer(c_int32_t) :: status
    if (c_associated(bed%handle)) status = c_bed_free(bed%handle)
    bed%handle = c_null_ptr
  end subroutine

  !> The bed's threshold Froude number.
  function splash_bed_threshold(bed, fr_c) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(out) :: fr_c
    integer(c_int32_t) :: status
    status = c_bed_threshold(bed%handle, fr_c)
  end function

  function bed_ejecta_scalar(bed, fr, theta, n_ej) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr, theta
    real(c_double), intent(out) :: n_ej
    integer(c_int32_t) :: status
    type(splash_ejecta_result_t) :: out
    status = c_bed_ejecta_mean(bed%handle, fr, theta, out)
    n_ej = out%n_ej
  end function

  function bed_ejecta_array(bed, fr, theta, n_ej) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr(:), theta(:)
    real(c_double), intent(out) :: n_ej(:)
    integer(c_int32_t) :: status
    if (size(theta) /= size(fr) .or. size(n_ej) /= size(fr)) then
      status = splash_size_mismatch("splash_bed_ejecta", "fr, theta, n_ej", size(fr))
      return
    end if
    status = c_bed_ejecta_mean_n(bed%handle, size(fr, kind=c_int64_t), fr, theta, n_ej)
  end function

  function bed_rebound_scalar(bed, fr, theta, e, e_z) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr, theta
    real(c_double), intent(out) :: e, e_z
    integer(c_int32_t) :: status
    status = c_bed_rebound_mean(bed%handle, fr, theta, e, e_z)
  end function

  function bed_rebound_array(bed, fr, theta, e, e_z) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr(:), theta(:)
    real(c_double), intent(out) :: e(:), e_z(:)
    integer(c_int32_t) :: status
    if (size(theta) /= size(fr) .or. size(e) /= size(fr) .or. size(e_z) /= size(fr)) then
      status = splash_size_mismatch("splash_bed_rebound", "fr, theta, e, e_z", size(fr))
      return
    end if
    status = c_bed_rebound_mean_n(bed%handle, size(fr, kind=c_int64_t), fr, theta, e, e_z)
  end function

  !> Fr = V / sqrt(g d), from SI values (m/s, m, m/s^2).
  function splash_froude_number(speed, diameter, gravity, fr) result(status)
    real(c_double), intent(in) :: speed, diameter, gravity
    real(c_double), intent(out) :: fr
    integer(c_int32_t) :: status
    status = c_froude_number(speed, diameter, gravity, fr)
  end function

  !> Co = 6 Gamma / (rho_p d^2 g), from SI values (N/m, kg/m^3, m, m/s^2).
  function splash_cohesion_number(surface_tension, density, diameter, gravity, co) result(status)
    real(c_double), intent(in) :: surface_tension, density, diameter, gravity
    real(c_double), intent(out) :: co
    integer(c_int32_t) :: status
    status = c_cohesion_number(surface_tension, density, diameter, gravity, co)
  end function

end module splash
