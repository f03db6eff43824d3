! The Fortran module (src/bindings/fortran/splash.f90) as a host code uses it, built with
! -ffpe-trap=invalid,zero,overflow: the paper's laws (Eqs. 8-11, 22-23) at known points, batched calls
! equal to scalar ones, and bad input returning an error status with a message instead of a trap; and
! the splash events (module splash_events): the same seed the same events, every event within the
! energy bound, the moments' mean count equal to Eq. 10's N_ej.
program test_splash_fortran
  use, intrinsic :: iso_c_binding, only: c_double
  use splash
  use splash_events
  implicit none
  type(splash_model_t) :: model, missing
  type(splash_bed_t) :: bed
  type(splash_ejecta_result_t) :: detail
  real(c_double), parameter :: pi = 3.14159265358979323846_c_double
  real(c_double) :: e, e_z, n, fr_c, expected, fr(3), theta(3), co(3), omega(3), n_ej(3), n_bed(3), e3(3), ez3(3)
  character(len=:), allocatable :: name
  integer :: failures, count, i

  failures = 0
  call check(splash_open(model, "ralaiarisoa2022", SPLASH_RANGE_ERROR) == SPLASH_OK, "open the default model")
  call check(splash_model_name(model) == "ralaiarisoa2022", "model name")

  ! Eqs. 8-9 at 45 deg: e = 0.87 - 0.72 sin(theta), e_z = 0.30 / sin(theta) - 0.15.
  call check(splash_rebound(model, pi / 4, e, e_z) == SPLASH_OK, "rebound")
  call check(abs(e - (0.87_c_double - 0.72_c_double * sin(pi / 4))) < 1e-14_c_double, "e, Eq. 8")
  call check(abs(e_z - (0.30_c_double / sin(pi / 4) - 0.15_c_double)) < 1e-14_c_double, "e_z, Eq. 9")

  ! Eqs. 10-11 on a dry bed: N_ej = 0.61 (1 - e^2) (Fr - 12).
  call check(splash_ejecta(model, 40.0_c_double, pi / 4, 0.0_c_double, 0.0_c_double, n) == SPLASH_OK, "dry ejecta")
  expected = 0.61_c_double * (1 - e * e) * (40 - 12)
  call check(abs(n - expected) < 1e-12_c_double * expected, "N_ej, Eqs. 10-11")

  ! Eq. 22 on a bed at Co = 100, Omega = 1 %: Fr_c = 12 (100 / 5)^0.4.
  call check(splash_bed_open(bed, model, 100.0_c_double, 0.01_c_double) == SPLASH_OK, "open a bed")
  call check(splash_bed_threshold(bed, fr_c) == SPLASH_OK, "bed threshold")
  call check(abs(fr_c - 12 * 20.0_c_double**0.4_c_double) < 1e-12_c_double * fr_c, "Fr_c, Eq. 22")
  call check(splash_ejecta_detail(model, 60.0_c_double, pi / 18, 100.0_c_double, 0.01_c_double, detail) == SPLASH_OK, &
             "ejecta detail")
  call check(detail%regime == SPLASH_REGIME_COHESIVE, "cohesive regime")

  ! Batched calls give the scalar calls' values, bit for bit.
  fr = [20.0_c_double, 60.0_c_double, 120.0_c_double]
  theta = [pi / 18, pi / 6, pi / 3]
  co = 100
  omega = 0.01_c_double
  call check(splash_ejecta(model, fr, theta, co, omega, n_ej) == SPLASH_OK, "batched ejecta")
  call check(splash_bed_ejecta(bed, fr, theta, n_bed) == SPLASH_OK, "batched bed ejecta")
  call check(splash_rebound(model, theta, e3, ez3) == SPLASH_OK, "batched rebound")
  do i = 1, 3
    call check(splash_bed_ejecta(bed, fr(i), theta(i), n) == SPLASH_OK, "scalar bed ejecta")
    call check(n == n_ej(i) .and. n == n_bed(i), "batched equals scalar")
    call check(splash_rebound(model, theta(i), e, e_z) == SPLASH_OK .and. e == e3(i) .and. e_z == ez3(i), &
               "batched rebound equals scalar")
  end do
  ! The paper's law has no bond energy: on any bed its rebound is Eqs. 8-9.
  call check(splash_bed_rebound(bed, fr, theta, n_bed, n_ej) == SPLASH_OK, "batched bed rebound")
  call check(all(n_bed == e3) .and. all(n_ej == ez3), "bed rebound of the paper's law is Eqs. 8-9")
  call check(splash_bed_rebound(bed, fr(2), theta(2), e, e_z) == SPLASH_OK .and. e == e3(2), "scalar bed rebound")
  call check(splash_bed_rebound(bed, fr, theta(1:2), n_bed, n_ej) == SPLASH_ERROR_INVALID_ARGUMENT, "bed rebound sizes")
  call check(index(splash_error_message(), "splash_bed_rebound") > 0, "the size message: "//splash_error_message())

  ! Bad input: an error status and a message naming the argument, never a floating-point trap.
  call check(splash_ejecta(model, -1.0_c_double, pi / 4, 0.0_c_double, 0.0_c_double, n) &
             == SPLASH_ERROR_INVALID_ARGUMENT, "negative Fr refused")
  call check(index(splash_error_message(), "Fr") > 0, "the message names Fr: "//splash_error_message())
  call check(splash_rebound(model, 0.0_c_double, e, e_z) == SPLASH_ERROR_INVALID_ARGUMENT, "theta = 0 refused")
  call check(splash_ejecta(model, 150.0_c_double, pi / 4, 0.0_c_double, 0.0_c_double, n) == SPLASH_ERROR_OUT_OF_RANGE, &
             "Fr beyond the calibrated range refused under SPLASH_RANGE_ERROR")
  call check(splash_ejecta(model, fr, theta(1:2), co, omega, n_ej) == SPLASH_ERROR_INVALID_ARGUMENT, "size mismatch")
  call check(splash_error_message() == "splash_ejecta: the arrays fr, theta, co, omega, n_ej must each have " // &
             "3 elements", "a size mismatch says which arrays: " // splash_error_message())
  call check(splash_open(missing, "no-such-model", SPLASH_RANGE_ERROR) == SPLASH_ERROR_UNKNOWN_MODEL, "unknown model")

  ! Built-in models and helpers.
  call check(splash_builtin_model_count(count) == SPLASH_OK .and. count >= 3, "built-in models")
  call check(splash_builtin_model_name(1, name) == SPLASH_OK .and. len(name) > 0, "first built-in model's name")
  call check(splash_froude_number(2.0_c_double, 2.5e-4_c_double, 9.81_c_double, n) == SPLASH_OK, "Froude number")
  call check(abs(n - 2 / sqrt(9.81_c_double * 2.5e-4_c_double)) < 1e-12_c_double * n, "Fr = V / sqrt(g d)")
  call check(len(splash_version()) > 0, "version")

  call splash_bed_close(bed)
  call splash_close(model)
  call splash_close(model)  ! closing twice is harmless
  deallocate (name)         ! main-program variables live to the end: free it for LeakSanitizer
  call check_events()
  if (failures > 0) then
    print '(i0, a)', failures, " failed"
    error stop 1
  end if
  print '(a)', "all Fortran checks passed"

contains

  subroutine check_events()
    use, intrinsic :: iso_c_binding, only: c_int32_t, c_int64_t
    integer, parameter :: n = 200
    type(splash_model_t) :: dry, means_only
    type(splash_bed_t) :: dry_bed, plain_bed
    type(splash_generator_t) :: g1, g2, stream
    type(splash_moments_t) :: m
    type(splash_means_t) :: one, many(3)
    type(splash_means_table_t) :: table
    real(c_double) :: frs(n), thetas(n), vx(n), vz(n), vx2(n), vz2(n), energy, n_mean
    real(c_double), allocatable :: ex(:), ez(:), ex2(:), ez2(:)
    logical :: reb(n), reb2(n), has, bounded
    integer(c_int32_t) :: counts(n), counts2(n)
    integer :: j, k, first
    call check(splash_open(dry, "dem2d-dry", SPLASH_RANGE_ERROR) == SPLASH_OK, "open dem2d-dry")
    call check(splash_has_distributions(dry, has) == SPLASH_OK .and. has, "dem2d-dry has distributions")
    call check(splash_bed_open(dry_bed, dry, 0.0_c_double, 0.0_c_double) == SPLASH_OK, "open the dry bed")
    call check(splash_generator_open(g1, 42_c_int64_t) == SPLASH_OK, "open a generator")
    call check(splash_generator_open(g2, 42_c_int64_t) == SPLASH_OK, "open a second generator")
    do j = 1, n
      frs(j) = 20 + 0.3_c_double * j
      thetas(j) = (10 + mod(j, 80)) * pi / 180
    end do
    call check(splash_bed_sample(dry_bed, g1, frs, thetas, reb, vx, vz, counts, ex, ez) == SPLASH_OK, "sample")
    call check(splash_bed_sample(dry_bed, g2, frs, thetas, reb2, vx2, vz2, counts2, ex2, ez2) == SPLASH_OK, "sample again")
    call check(all(reb .eqv. reb2) .and. all(vz == vz2) .and. all(counts == counts2), "the same seed, the same events")
    call check(size(ex) == sum(counts) .and. size(ex) == size(ex2), "one velocity per ejectum")
    call check(all(ex == ex2) .and. all(ez == ez2), "the same ejecta")
    bounded = .true.
    first = 1
    do j = 1, n
      energy = vx(j)**2 + vz(j)**2
      do k = first, first + counts(j) - 1
        energy = energy + ex(k)**2 + ez(k)**2
      end do
      first = first + counts(j)
      bounded = bounded .and. energy <= frs(j)**2 * (1 + 1e-12_c_double)
    end do
    call check(bounded, "no event carries more energy than its impact")
    call check(splash_bed_moments(dry_bed, 40.0_c_double, pi / 6, m) == SPLASH_OK, "moments")
    call check(splash_bed_ejecta(dry_bed, 40.0_c_double, pi / 6, n_mean) == SPLASH_OK, "mean ejecta")
    call check(abs(m%ejecta_count_mean - n_mean) < 1e-12_c_double * n_mean, "moments' count = Eq. 10's N_ej")
    call check(splash_bed_moments_over(dry_bed, SPLASH_SPEEDS_EXPONENTIAL, 30.0_c_double, 0.0_c_double, pi / 6, m) &
               == SPLASH_OK .and. m%energy_ratio > 0 .and. m%energy_ratio < 1, "moments over exponential speeds")
    ! The splash's means and fluxes: the moments' count and momentum out, the rebound and the ejecta
    ! apart; over an array, the scalar calls; arrays of other sizes refused.
    call check(splash_bed_moments(dry_bed, 40.0_c_double, pi / 6, m) == SPLASH_OK, "moments again")
    call check(splash_bed_means(dry_bed, 40.0_c_double, pi / 6, one) == SPLASH_OK, "means")
    call check(abs(one%ejecta_count - m%ejecta_count_mean) < 1e-12_c_double * one%ejecta_count, "means' count")
    call check(abs(one%rebound_momentum_x + one%ejecta_momentum_x - m%momentum_out_x) < 1e-10_c_double, &
               "rebound and ejecta momenta = momentum out")
    call check(abs((one%rebound_energy + one%ejecta_energy) / one%impact_energy - m%energy_ratio) < 1e-12_c_double, &
               "rebound and ejecta energies = energy ratio")
    call check(splash_bed_means(dry_bed, [20.0_c_double, 40.0_c_double, 60.0_c_double], [pi / 6, pi / 6, pi / 6], &
                                many) == SPLASH_OK, "means over an array")
    call check(many(2)%ejecta_energy == one%ejecta_energy .and. many(3)%impact_energy == 1800, "array = scalar calls")
    call check(splash_bed_means(dry_bed, [20.0_c_double, 40.0_c_double], [pi / 6, pi / 6], many) == &
               SPLASH_ERROR_INVALID_ARGUMENT, "means: arrays of other sizes refused")
    call check(index(splash_error_message(), "splash_bed_means: the arrays fr, theta, means must each have 2") > 0, &
               "means: the size error's message")
    call check(splash_bed_means_over(dry_bed, SPLASH_SPEEDS_EXPONENTIAL, 30.0_c_double, 0.0_c_double, pi / 6, one) &
               == SPLASH_OK .and. abs(one%impact_energy - 900) < 1e-6_c_double * 900, "means over exponential speeds")
    ! The means tabulated: at a node, splash_bed_means; a point outside refused.
    call check(splash_means_table_open(table, dry_bed, 20.0_c_double, 80.0_c_double, 7, pi / 18, 5 * pi / 18, 5) == &
               SPLASH_OK, "open a means table")
    call check(splash_bed_means(dry_bed, 40.0_c_double, pi / 6, one) == SPLASH_OK, "means at a node")
    call check(splash_means_table_at(table, [40.0_c_double, 50.0_c_double, 60.0_c_double], [pi / 6, pi / 6, pi / 6], &
                                     many) == SPLASH_OK, "table lookups")
    call check(abs(many(1)%ejecta_energy - one%ejecta_energy) < 1e-12_c_double * one%ejecta_energy, "the table at a node")
    call check(splash_means_table_at(table, [40.0_c_double, 90.0_c_double, 60.0_c_double], [pi / 6, pi / 6, pi / 6], &
                                     many) == SPLASH_ERROR_INVALID_ARGUMENT, "a point outside the table refused")
    call check(index(splash_error_message(), "Fr[1] = 90 is invalid: the table covers [20, 80]") > 0, &
               "the table's message")
    call splash_means_table_close(table)
    call check(splash_generator_split(g1, stream) == SPLASH_OK, "split a generator")

    call check(splash_open(means_only, "beladjine2007", SPLASH_RANGE_EXTRAPOLATE) == SPLASH_OK, "open beladjine2007")
    call check(splash_has_distributions(means_only, has) == SPLASH_OK .and. .not. has, "beladjine2007 gives means only")
    call check(splash_bed_open(plain_bed, means_only, 0.0_c_double, 0.0_c_double) == SPLASH_OK, "open its bed")
    call check(splash_bed_sample(plain_bed, g1, frs, thetas, reb, vx, vz, counts, ex, ez) &
               == SPLASH_ERROR_INVALID_ARGUMENT, "a means-only model cannot sample")
    call check(index(splash_error_message(), "means only") > 0, "and says so: "//splash_error_message())
    call splash_generator_close(stream)
    call splash_generator_close(g1)
    call splash_generator_close(g2)
    call splash_bed_close(plain_bed)
    call splash_bed_close(dry_bed)
    call splash_close(means_only)
    call splash_close(dry)
  end subroutine

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', "FAIL: ", what
      failures = failures + 1
    end if
  end subroutine

end program
