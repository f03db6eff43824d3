! Fortran interface to the splash events of the runtime library (include/splash/splash.h, "Splash
! events"): generators, batched sampling, moments and means. A companion of module `splash` (whose model and bed
! types it takes), over the C API through iso_c_binding. Velocities are in units of sqrt(g d), x along
! the impact's horizontal motion, z up; angles in radians. Every function returns a status as in module
! `splash` (splash_error_message() says what was wrong). Documented in docs/hosts/fortran.md.
module splash_events
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_associated, c_double, c_int8_t, c_int32_t, c_int64_t
  use splash, only: splash_model_t, splash_bed_t, SPLASH_OK, SPLASH_ERROR_INVALID_ARGUMENT, SPLASH_ERROR_BUFFER_TOO_SMALL, &
                    splash_size_mismatch
  implicit none
  private

  ! Distributions of impact Froude numbers for splash_bed_moments_over.
  integer(c_int32_t), parameter, public :: SPLASH_SPEEDS_LOGNORMAL = 0, SPLASH_SPEEDS_TRUNCATED_NORMAL = 1, &
                                           SPLASH_SPEEDS_EXPONENTIAL = 2

  !> A random generator (xoshiro256**): the same seed gives the same events everywhere. One per thread.
  type, public :: splash_generator_t
    type(c_ptr) :: handle = c_null_ptr
  end type

  !> Means and variances of the splash event of an impact (splash_moments of splash.h).
  type, public, bind(C) :: splash_moments_t
    real(c_double) :: rebound_probability = 0
    real(c_double) :: e_mean = 0, e_var = 0
    real(c_double) :: rebound_angle_mean = 0, rebound_angle_var = 0
    real(c_double) :: rebound_vx_mean = 0, rebound_vx_var = 0, rebound_vz_mean = 0, rebound_vz_var = 0
    real(c_double) :: ejecta_count_mean = 0, ejecta_count_var = 0
    real(c_double) :: ejection_speed_mean = 0, ejection_speed_var = 0
    real(c_double) :: ejection_angle_mean = 0, ejection_angle_var = 0
    real(c_double) :: ejection_vx_mean = 0, ejection_vx_var = 0, ejection_vz_mean = 0, ejection_vz_var = 0
    real(c_double) :: ejecta_vz_flux = 0, energy_ratio = 0
    real(c_double) :: momentum_in_x = 0, momentum_in_z = 0, momentum_out_x = 0, momentum_out_z = 0
  end type

  !> What a continuum code integrates of the splash, per impact (splash_means of splash.h): the rebound's
  !> velocity given a rebound, the ejecta's per ejected grain (sqrt(g d)); per impact, the rebound's and
  !> the ejecta's momenta (m sqrt(g d)) and kinetic energies (m g d), m the impactor's mass.
  type, public, bind(C) :: splash_means_t
    real(c_double) :: rebound_probability = 0
    real(c_double) :: rebound_vx = 0, rebound_vz = 0
    real(c_double) :: ejecta_count = 0
    real(c_double) :: ejecta_vx = 0, ejecta_vz = 0
    real(c_double) :: rebound_momentum_x = 0, rebound_momentum_z = 0
    real(c_double) :: ejecta_momentum_x = 0, ejecta_momentum_z = 0
    real(c_double) :: rebound_energy = 0, ejecta_energy = 0
    real(c_double) :: impact_momentum_x = 0, impact_momentum_z = 0, impact_energy = 0
  end type

  !> A bed's means tabulated over (Fr, theta), interpolated bilinearly (splash_means_table of splash.h):
  !> for a per-cell lookup, about 40 ns a point against 35 us a splash_bed_means call.
  type, public :: splash_means_table_t
    type(c_ptr) :: handle = c_null_ptr
  end type

  public :: splash_means_table_open, splash_means_table_close, splash_means_table_at
  public :: splash_generator_open, splash_generator_close, splash_generator_split, splash_has_distributions
  public :: splash_bed_sample, splash_bed_moments, splash_bed_moments_over, splash_bed_means, splash_bed_means_over

  !> The splash's means and fluxes: one impact, or arrays of impacts (one library call).
  interface splash_bed_means
    module procedure means_scalar, means_array
  end interface

  interface  ! the C API, as declared in splash.h
    function c_generator_open(seed, generator) bind(C, name="splash_generator_open") result(s)
      import :: c_int64_t, c_ptr, c_int32_t
      integer(c_int64_t), value :: seed  ! a uint64_t in C: the same 64 bits
      type(c_ptr), intent(out) :: generator
      integer(c_int32_t) :: s
    end function
    function c_generator_free(generator) bind(C, name="splash_generator_free") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: generator
      integer(c_int32_t) :: s
    end function
    function c_generator_split(generator, stream) bind(C, name="splash_generator_split") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: generator
      type(c_ptr), intent(out) :: stream
      integer(c_int32_t) :: s
    end function
    function c_model_has_distributions(model, has) bind(C, name="splash_model_has_distributions") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: model
      integer(c_int32_t), intent(out) :: has
      integer(c_int32_t) :: s
    end function
    function c_bed_sample_n(bed, generator, n, fr, theta, rebound, rebound_vx, rebound_vz, ejecta_count, &
                            energy_limited, capacity, ejecta_vx, ejecta_vz, total) bind(C, name="splash_bed_sample_n") &
        result(s)
      import :: c_ptr, c_int64_t, c_double, c_int8_t, c_int32_t
      type(c_ptr), value :: bed, generator
      integer(c_int64_t), value :: n, capacity
      real(c_double), intent(in) :: fr(*), theta(*)
      integer(c_int8_t), intent(out) :: rebound(*), energy_limited(*)
      real(c_double), intent(out) :: rebound_vx(*), rebound_vz(*), ejecta_vx(*), ejecta_vz(*)
      integer(c_int32_t), intent(out) :: ejecta_count(*)
      integer(c_int64_t), intent(out) :: total
      integer(c_int32_t) :: s
    end function
    function c_bed_moments(bed, fr, theta, out) bind(C, name="splash_bed_moments") result(s)
      import :: c_ptr, c_double, c_int32_t, splash_moments_t
      type(c_ptr), value :: bed
      real(c_double), value :: fr, theta
      type(splash_moments_t), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    function c_bed_moments_over(bed, family, a, b, theta, out) bind(C, name="splash_bed_moments_over") result(s)
      import :: c_ptr, c_double, c_int32_t, splash_moments_t
      type(c_ptr), value :: bed
      integer(c_int32_t), value :: family
      real(c_double), value :: a, b, theta
      type(splash_moments_t), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    function c_bed_means_n(bed, n, fr, theta, out) bind(C, name="splash_bed_means_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t, splash_means_t
      type(c_ptr), value :: bed
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: fr(*), theta(*)
      type(splash_means_t), intent(inout) :: out(*)  ! written by C; inout: an assumed-size intent(out)
                                                     ! may not have a type with default values
      integer(c_int32_t) :: s
    end function
    function c_table_open(bed, fr_min, fr_max, fr_points, theta_min, theta_max, theta_points, table) &
        bind(C, name="splash_means_table_open") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t
      type(c_ptr), value :: bed
      real(c_double), value :: fr_min, fr_max, theta_min, theta_max
      integer(c_int64_t), value :: fr_points, theta_points
      type(c_ptr), intent(out) :: table
      integer(c_int32_t) :: s
    end function
    function c_table_free(table) bind(C, name="splash_means_table_free") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: table
      integer(c_int32_t) :: s
    end function
    function c_table_at_n(table, n, fr, theta, out) bind(C, name="splash_means_table_at_n") result(s)
      import :: c_ptr, c_double, c_int32_t, c_int64_t, splash_means_t
      type(c_ptr), value :: table
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: fr(*), theta(*)
      type(splash_means_t), intent(inout) :: out(*)  ! written by C (inout: see c_bed_means_n)
      integer(c_int32_t) :: s
    end function
    function c_bed_means_over(bed, family, a, b, theta, out) bind(C, name="splash_bed_means_over") result(s)
      import :: c_ptr, c_double, c_int32_t, splash_means_t
      type(c_ptr), value :: bed
      integer(c_int32_t), value :: family
      real(c_double), value :: a, b, theta
      type(splash_means_t), intent(out) :: out
      integer(c_int32_t) :: s
    end function
  end interface

contains

  !> A generator seeded with `seed` (any 64-bit integer).
  function splash_generator_open(generator, seed) result(status)
    type(splash_generator_t), intent(out) :: generator
    integer(c_int64_t), intent(in) :: seed
    integer(c_int32_t) :: status
    status = c_generator_open(seed, generator%handle)
  end function

  subroutine splash_generator_close(generator)
    type(splash_generator_t), intent(inout) :: generator
    integer(c_int32_t) :: status
    if (c_associated(generator%handle)) status = c_generator_free(generator%handle)
    generator%handle = c_null_ptr
  end subroutine

  !> A generator for another stream (a thread, a task), seeded from this one's next draw.
  function splash_generator_split(generator, stream) result(status)
    type(splash_generator_t), intent(inout) :: generator
    type(splash_generator_t), intent(out) :: stream
    integer(c_int32_t) :: status
    status = c_generator_split(generator%handle, stream%handle)
  end function

  !> Whether the model can sample (has distributions) or gives means only.
  function splash_has_distributions(model, has) result(status)
    type(splash_model_t), intent(in) :: model
    logical, intent(out) :: has
    integer(c_int32_t) :: status, flag
    status = c_model_has_distributions(model%handle, flag)
    has = flag == 1
  end function

  !> size(fr) events on the bed, drawn in order with `generator`. Per event i: rebound(i), its velocity
  !> (zero without a rebound), ejecta_count(i); the ejecta of all events one after another in
  !> ejecta_vx/vz (allocated here to their number), event 1's first.
  function splash_bed_sample(bed, generator, fr, theta, rebound, rebound_vx, rebound_vz, ejecta_count, ejecta_vx, &
                             ejecta_vz) result(status)
    type(splash_bed_t), intent(in) :: bed
    type(splash_generator_t), intent(inout) :: generator
    real(c_double), intent(in) :: fr(:), theta(:)
    logical, intent(out) :: rebound(:)
    real(c_double), intent(out) :: rebound_vx(:), rebound_vz(:)
    integer(c_int32_t), intent(out) :: ejecta_count(:)
    real(c_double), allocatable, intent(out) :: ejecta_vx(:), ejecta_vz(:)
    integer(c_int32_t) :: status
    integer(c_int8_t), allocatable :: flags(:), limited(:)
    integer(c_int64_t) :: n, total
    n = size(fr, kind=c_int64_t)
    if (any([size(theta), size(rebound), size(rebound_vx), size(rebound_vz), size(ejecta_count)] /= size(fr))) then
      status = splash_size_mismatch("splash_bed_sample", "fr, theta, rebound, rebound_vx, rebound_vz, ejecta_count", size(fr))
      return
    end if
    allocate (flags(n), limited(n), ejecta_vx(8 * n + 16), ejecta_vz(8 * n + 16))
    status = c_bed_sample_n(bed%handle, generator%handle, n, fr, theta, flags, rebound_vx, rebound_vz, ejecta_count, &
                            limited, size(ejecta_vx, kind=c_int64_t), ejecta_vx, ejecta_vz, total)
    if (status == SPLASH_ERROR_BUFFER_TOO_SMALL) then  ! the generator did not move: the same events again
      deallocate (ejecta_vx, ejecta_vz)
      allocate (ejecta_vx(total), ejecta_vz(total))
      status = c_bed_sample_n(bed%handle, generator%handle, n, fr, theta, flags, rebound_vx, rebound_vz, ejecta_count, &
                              limited, total, ejecta_vx, ejecta_vz, total)
    end if
    if (status /= SPLASH_OK) return
    rebound = flags /= 0
    ejecta_vx = ejecta_vx(1:total)  ! reallocated on assignment to the ejecta drawn
    ejecta_vz = ejecta_vz(1:total)
  end function

  !> Means and variances of the event of one impact.
  function splash_bed_moments(bed, fr, theta, moments) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr, theta
    type(splash_moments_t), intent(out) :: moments
    integer(c_int32_t) :: status
    status = c_bed_moments(bed%handle, fr, theta, moments)
  end function

  !> The same averaged over impacts at angle theta whose Froude numbers follow `family`
  !> (SPLASH_SPEEDS_LOGNORMAL: a, b = mu, sigma of ln Fr; SPLASH_SPEEDS_TRUNCATED_NORMAL: mu, sigma on
  !> Fr >= 0; SPLASH_SPEEDS_EXPONENTIAL: a = the mean).
  function splash_bed_moments_over(bed, family, a, b, theta, moments) result(status)
    type(splash_bed_t), intent(in) :: bed
    integer(c_int32_t), intent(in) :: family
    real(c_double), intent(in) :: a, b, theta
    type(splash_moments_t), intent(out) :: moments
    integer(c_int32_t) :: status
    status = c_bed_moments_over(bed%handle, family, a, b, theta, moments)
  end function

  function means_scalar(bed, fr, theta, means) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr, theta
    type(splash_means_t), intent(out) :: means
    integer(c_int32_t) :: status
    type(splash_means_t) :: one(1)
    status = c_bed_means_n(bed%handle, 1_c_int64_t, [fr], [theta], one)
    means = one(1)
  end function

  function means_array(bed, fr, theta, means) result(status)
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr(:), theta(:)
    type(splash_means_t), intent(out) :: means(:)
    integer(c_int32_t) :: status
    if (size(theta) /= size(fr) .or. size(means) /= size(fr)) then
      status = splash_size_mismatch("splash_bed_means", "fr, theta, means", size(fr))
      return
    end if
    status = c_bed_means_n(bed%handle, int(size(fr), c_int64_t), fr, theta, means)
  end function

  !> The splash's means and fluxes per impact over impacts at angle theta whose Froude numbers follow
  !> `family` (as splash_bed_moments_over).
  function splash_bed_means_over(bed, family, a, b, theta, means) result(status)
    type(splash_bed_t), intent(in) :: bed
    integer(c_int32_t), intent(in) :: family
    real(c_double), intent(in) :: a, b, theta
    type(splash_means_t), intent(out) :: means
    integer(c_int32_t) :: status
    status = c_bed_means_over(bed%handle, family, a, b, theta, means)
  end function

  !> Tabulates the bed's means at fr_points Froude numbers from fr_min to fr_max and theta_points angles
  !> (radians) from theta_min to theta_max: fr_points * theta_points calls of splash_bed_means.
  function splash_means_table_open(table, bed, fr_min, fr_max, fr_points, theta_min, theta_max, theta_points) &
      result(status)
    type(splash_means_table_t), intent(out) :: table
    type(splash_bed_t), intent(in) :: bed
    real(c_double), intent(in) :: fr_min, fr_max, theta_min, theta_max
    integer, intent(in) :: fr_points, theta_points
    integer(c_int32_t) :: status
    status = c_table_open(bed%handle, fr_min, fr_max, int(fr_points, c_int64_t), theta_min, theta_max, &
                          int(theta_points, c_int64_t), table%handle)
  end function

  subroutine splash_means_table_close(table)
    type(splash_means_table_t), intent(inout) :: table
    integer(c_int32_t) :: status
    status = c_table_free(table%handle)
    table%handle = c_null_ptr
  end subroutine

  !> The interpolated means at each (fr(i), theta(i)); a point outside the table is an error naming it.
  function splash_means_table_at(table, fr, theta, means) result(status)
    type(splash_means_table_t), intent(in) :: table
    real(c_double), intent(in) :: fr(:), theta(:)
    type(splash_means_t), intent(out) :: means(:)
    integer(c_int32_t) :: status
    if (size(theta) /= size(fr) .or. size(means) /= size(fr)) then
      status = splash_size_mismatch("splash_means_table_at", "fr, theta, means", size(fr))
      return
    end if
    status = c_table_at_n(table%handle, int(size(fr), c_int64_t), fr, theta, means)
  end function

end module splash_events
